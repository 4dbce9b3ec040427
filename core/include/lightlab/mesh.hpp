#pragma once

#include "lightlab/camera.hpp"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lightlab {

/// An indexed triangle mesh in object space: three indices per triangle,
/// counter-clockwise seen from outside, one normal per position.
struct TriangleMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;

  std::size_t triangleCount() const { return indices.size() / 3; }
  Aabb bounds() const;
};

enum class BuiltinMesh { Cube, Sphere, Torus, Plane };

/// Tessellation of the curved built-ins. The contract asks for at least 64
/// segments around and 32 from pole to pole for the sphere.
struct Tessellation {
  int segments = 64;  ///< around the axis (sphere, torus major circle)
  int rings = 32;     ///< pole to pole (sphere), around the tube (torus)
};

inline constexpr float kTorusMajorRadius = 0.7f;
inline constexpr float kTorusMinorRadius = 0.3f;

/// The slides' cube: [-1,1]³, 24 vertices (4 per face), flat face normals.
TriangleMesh makeCube();
/// Unit sphere at the origin with smooth normals.
TriangleMesh makeSphere(Tessellation tess = {});
/// Torus about the y axis, radii kTorusMajorRadius and kTorusMinorRadius.
TriangleMesh makeTorus(Tessellation tess = {});
/// The square [-1,1]² in the xz plane, normal +y.
TriangleMesh makePlane();
TriangleMesh makeBuiltinMesh(BuiltinMesh kind, Tessellation tess = {});

const char* builtinMeshName(BuiltinMesh kind);

}  // namespace lightlab
