#pragma once

// Which lighting program a draw needs: every choice that changes the
// shader's code path, compiled in as a constant (shaders/lighting.glsl's
// header lists them) instead of branched on at run time. A program per
// variant is built on first use and kept (render/program_cache.hpp).

#include "lightlab/light.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/shading.hpp"
#include "render/term_view.hpp"

#include <array>
#include <span>
#include <string>
#include <tuple>
#include <vector>

namespace lightlab {

struct LightingVariant {
  int pointLights = 1;        ///< of the first kMaxLights lights of the scene
  int directionalLights = 0;  ///< pointLights + directionalLights <= kMaxLights
  LightingModel model = LightingModel::Phong;
  ShadingMode shading = ShadingMode::Fragment;
  SpecularNormalisation normalisation = SpecularNormalisation::None;
  TermView terms = TermView::All;

  // Written out rather than a defaulted <=>, which clang-tidy 14 misreads
  // (modernize-use-nullptr on the synthesised comparison).
  auto tied() const { return std::tie(pointLights, directionalLights, model, shading, normalisation, terms); }
  friend bool operator==(const LightingVariant& a, const LightingVariant& b) { return a.tied() == b.tied(); }
  friend bool operator<(const LightingVariant& a, const LightingVariant& b) { return a.tied() < b.tied(); }
};

/// The variant that draws `lighting` with `lights` (only the first
/// kMaxLights count, as in core) and the term view `terms`.
LightingVariant lightingVariantFor(const LightingSettings& lighting, std::span<const Light> lights,
                                   TermView terms = TermView::All);

/// "points 2, directional 1, blinn-phong, vertex, energy, diffuse": for
/// logs, errors and test names.
std::string describe(const LightingVariant& v);

/// The defines of a lit stage (phong.vert, phong.frag) for `v`: the shader
/// constants (render/shader_constants.hpp), then the variant's own.
std::vector<std::string> lightingDefines(const LightingVariant& v);

/// The variants one step from `v` that a user reaches with one action: the
/// other lighting model, the other shading mode, the other normalisation, a
/// light more or fewer, a light switched to the other type, and the other
/// term views; the ones most likely first. `v` itself is not among them.
std::vector<LightingVariant> likelyNextVariants(const LightingVariant& v);

/// The order in which a program of `lightingVariantFor(..., lights, ...)`
/// takes the lights: indices into `lights`, point lights first, then
/// directional ones, each in scene order, at most kMaxLights in all. A
/// fixed array: the renderer asks for it every draw, without allocating.
struct LightUploadOrder {
  std::array<int, kMaxLights> indices{};
  std::size_t count = 0;
  const int* begin() const { return indices.data(); }
  const int* end() const { return indices.data() + count; }
};
LightUploadOrder lightUploadOrder(std::span<const Light> lights);

}  // namespace lightlab
