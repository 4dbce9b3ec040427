#pragma once

// The CPU side of the agreement tests: every pixel computed from core alone,
// by casting the pixel centre's ray against the scene's triangles and shading
// the hit with core's equation. Nothing here touches GL.

#include "lightlab/camera.hpp"
#include "lightlab/mesh.hpp"
#include "lightlab/scene.hpp"

#include <cstdint>
#include <vector>

namespace lightlab::testing {

struct ReferenceImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;    ///< top row first
  std::vector<std::int32_t> faceId;  ///< -1 background; else which smooth face the pixel sees
  std::vector<float> depth;          ///< the ray's distance to the hit (world units); infinity for background
};

/// `meshes[i]` is the object-space mesh of scene.objects[i]. `flatFaces[i]`
/// says whether object i has flat faces of two triangles each (cube, plane),
/// so face edges count as discontinuities.
ReferenceImage renderReference(const Scene& scene, const Camera& camera, const std::vector<TriangleMesh>& meshes,
                               const std::vector<bool>& flatFaces, int width, int height);

/// Pixels at least `margin` pixels (Chebyshev) away from any pixel with a
/// different faceId: where the two images must agree.
std::vector<bool> interiorMask(const ReferenceImage& image, int margin);

}  // namespace lightlab::testing
