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
@if YOUR_WORLD_NORMAL

// GLSL ES 1.00 (WebGL 1's) has no transpose() or inverse(): GLSL ES 3.00's, written out for your function.
mat3 transpose(mat3 m) {
  return mat3(m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]);
}
mat3 inverse(mat3 m) {  // the adjugate over the determinant: its rows are b×c, c×a, a×b for columns a, b, c
  vec3 a = m[0], b = m[1], c = m[2];
  return transpose(mat3(cross(b, c), cross(c, a), cross(a, b))) / dot(a, cross(b, c));
}

${YOUR_FUNCTION_LINE}
@endif

void main() {
  gl_Position = u_MvpMatrix * a_Position;
@if PER_VERTEX
@if YOUR_WORLD_NORMAL
  v_Color = shade((u_ModelMatrix * a_Position).xyz, worldNormal(u_ModelMatrix, a_Normal));  // your function's normal
@else
  v_Color = shade((u_ModelMatrix * a_Position).xyz, u_NormalMatrix * a_Normal);
@endif
@else
  v_Position = (u_ModelMatrix * a_Position).xyz;
@if YOUR_WORLD_NORMAL
  v_Normal = worldNormal(u_ModelMatrix, a_Normal);  // your function, in place of N·n
@else
  v_Normal = u_NormalMatrix * a_Normal;
@endif
@endif
}
