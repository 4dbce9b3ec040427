#pragma once

#include "render/scene_renderer.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace lightlab {

/// Draws `left` in the columns [0, splitX) of `viewport` and `right` in
/// [splitX, width), both with the same camera, into the bound framebuffer:
/// the split view (Phong | Blinn-Phong, per vertex | per fragment).
RenderReport drawSplit(SceneRenderer& renderer, const Scene& left, const Scene& right, const Camera& camera,
                       MeshLibrary& meshes, const std::filesystem::path& baseFolder, Viewport viewport,
                       const RenderOptions& options, int splitX);
/// The same with each side drawn by its own renderer (a shader exercise:
/// the student's program on the left, the shipped one on the right).
RenderReport drawSplit(SceneRenderer& leftRenderer, const Scene& left, SceneRenderer& rightRenderer, const Scene& right,
                       const Camera& camera, MeshLibrary& meshes, const std::filesystem::path& baseFolder,
                       Viewport viewport, const RenderOptions& options, int splitX);

/// The largest per-channel difference of two RGBA8 images of the same size,
/// in 8-bit steps, where it is (top row first), and how many pixels differ.
struct DifferenceMeasure {
  int maxDifference = 0;
  int x = -1;
  int y = -1;
  std::size_t differing = 0;
};
DifferenceMeasure measureDifference(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b, int width,
                                    int height);

/// The difference view: renders two scenes (Phong and Blinn-Phong) offscreen
/// and composites max over channels of |A − B| as a heat map
/// (shaders/difference.frag) into the framebuffer bound at the call.
class DifferenceRenderer {
 public:
  static std::unique_ptr<DifferenceRenderer> create(const ShaderFileSource& shaders, std::string* error);
  ~DifferenceRenderer();
  DifferenceRenderer(const DifferenceRenderer&) = delete;
  DifferenceRenderer& operator=(const DifferenceRenderer&) = delete;

  /// `gain` scales the difference before the ramp: 1 shows 255/255 as white.
  RenderReport draw(SceneRenderer& renderer, const Scene& a, const Scene& b, const Camera& camera, MeshLibrary& meshes,
                    const std::filesystem::path& baseFolder, Viewport viewport, const RenderOptions& options,
                    float gain);
  /// The same with each scene drawn by its own renderer (a shader exercise:
  /// the student's program as A, the shipped one as B).
  RenderReport draw(SceneRenderer& rendererA, const Scene& a, SceneRenderer& rendererB, const Scene& b,
                    const Camera& camera, MeshLibrary& meshes, const std::filesystem::path& baseFolder,
                    Viewport viewport, const RenderOptions& options, float gain);

  /// Reads back the two images of the last draw and measures them. Costs
  /// two full readbacks: call on demand, not every frame.
  DifferenceMeasure measureLast() const;

 private:
  DifferenceRenderer();
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lightlab
