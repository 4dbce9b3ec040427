#pragma once

#include "render/mesh_library.hpp"
#include "render/overlay_renderer.hpp"
#include "render/probe_reading.hpp"

#include "lightlab/camera.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/transform.hpp"

#include <cstddef>
#include <filesystem>
#include <map>
#include <tuple>
#include <vector>

namespace lightlab {

/// The normal-matrix lesson's colours (0xAABBGGRR, ImGui's IM_COL32): green
/// for the correct n' = (M⁻¹)ᵀ n, orange for what the model matrix makes of
/// n (M n, or M·(n, 1) when that is the choice). The window's legend, the
/// lines in the view and the handouts use these.
inline constexpr unsigned int kCorrectNormalColour = 0xFF5AE65Au;
inline constexpr unsigned int kWrongNormalColour = 0xFF3C8CFFu;

/// 0xAABBGGRR (ImGui's IM_COL32) as an RGBA colour in [0, 1].
glm::vec4 colourFromRgba32(unsigned int rgba);

/// What the Teach tools draw over the scene, the same in the viewer and in
/// a lesson's handout: the normal-matrix lesson's sampled normals and the
/// vector probe's arrows. Keeps each mesh's normal sample while the mesh
/// is the same (sampling a large model costs more than a frame). Draws into
/// the bound framebuffer; needs the context current.
class TeachOverlays {
 public:
  explicit TeachOverlays(OverlayRenderer& overlay) : m_overlay(&overlay) {}

  /// An even sample of the normals (sampleNormals), at most kMaxNormalLines
  /// in the whole scene: the correct direction (M⁻¹)ᵀ n in one colour and
  /// the model matrix's (`mode` when it is M or M·(n, 1), else M) in
  /// another. Normals on the far side of the surface are left out and the
  /// rest are depth-tested, so no line shows through the object.
  void drawNormals(const Scene& scene, NormalTransformMode mode, bool vertexNormals, bool faceNormals,
                   const Camera& camera, Viewport viewport, MeshLibrary& meshes, const std::filesystem::path& base);

  /// The probe's n, l, v, r, h arrows for `light` at the reading's point.
  void drawProbe(const ProbeReading& reading, std::size_t light, const Camera& camera, Viewport viewport);

 private:
  struct SampleKey {
    const TriangleMesh* mesh;
    std::size_t positions;
    std::size_t indices;
    std::size_t budget;
    bool faces;
    bool operator<(const SampleKey& o) const {
      return std::tie(mesh, positions, indices, budget, faces) <
             std::tie(o.mesh, o.positions, o.indices, o.budget, o.faces);
    }
  };
  const std::vector<NormalSample>& samplesOf(const TriangleMesh& mesh, std::size_t budget, bool faces);

  OverlayRenderer* m_overlay;
  std::map<SampleKey, std::vector<NormalSample>> m_samples;
};

}  // namespace lightlab
