// Lit mesh, vertex stage. With LIGHTLAB_PER_VERTEX the equation runs here
// (Gouraud, as the slides' vertex shaders); otherwise the world position and
// normal go to the fragment stage.
#include "lighting.glsl"

layout(location = 0) in vec3 a_Position;
layout(location = 1) in vec3 a_Normal;

uniform mat4 u_ModelMatrix;
uniform mat4 u_ViewProjectionMatrix;
// Inverse transpose of the model matrix's 3x3, computed once per draw on the
// CPU (core's normalMatrixOf), never per vertex here.
uniform mat3 u_NormalMatrix;
// Zero except in the normal-matrix lesson's "M applied to (n, 1)" mode.
uniform vec3 u_NormalOffset;

#ifdef LIGHTLAB_PER_VERTEX
out vec3 v_Color;
#else
out vec3 v_WorldPosition;
out vec3 v_WorldNormal;
#endif

// The world-space normal of object-space `normal` (exercise-normal-matrix
// replaces this function; see lighting.glsl). Here the inverse transpose
// comes from the CPU, so modelMatrix goes unused; shadePoint normalises.
vec3 worldNormal(mat4 modelMatrix, vec3 normal) {
  return u_NormalMatrix * normal + u_NormalOffset;
}

void main() {
  vec4 world = u_ModelMatrix * vec4(a_Position, 1.0);
  vec3 normal = worldNormal(u_ModelMatrix, a_Normal);
  gl_Position = u_ViewProjectionMatrix * world;
#ifdef LIGHTLAB_PER_VERTEX
  // Unclamped: interpolated, then clamped when written, as the slides do.
  v_Color = shadePoint(world.xyz, normal);
#else
  v_WorldPosition = world.xyz;
  v_WorldNormal = normal;
#endif
}
