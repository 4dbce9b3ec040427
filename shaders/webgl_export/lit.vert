@if PER_VERTEX
// Vertex shader: the lighting equation at each vertex (Gouraud shading, as
// the slides' vertex shaders), its colour interpolated across the triangle.
@else
// Vertex shader: the world position and normal, for the fragment shader to light.
@endif
attribute vec4 a_Position;  // object space
attribute vec3 a_Normal;    // object space
uniform mat4 u_MvpMatrix;     // P·V·M: object space to clip space
uniform mat4 u_ModelMatrix;   // M: object space to world space
uniform mat3 u_NormalMatrix;  // N = transpose(inverse(M's 3×3)): normals stay perpendicular
@if PER_VERTEX
varying vec3 v_Color;  // unclamped: clamped per pixel after interpolation

${LIGHTING}
@else
varying vec3 v_Position;  // p, world space
varying vec3 v_Normal;    // N·n, world space, made unit per pixel
@endif

void main() {
  gl_Position = u_MvpMatrix * a_Position;
@if PER_VERTEX
  v_Color = shade((u_ModelMatrix * a_Position).xyz, u_NormalMatrix * a_Normal);
@else
  v_Position = (u_ModelMatrix * a_Position).xyz;
  v_Normal = u_NormalMatrix * a_Normal;
@endif
}
