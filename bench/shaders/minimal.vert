// Bench only (frame_time_bench's "minimal" column): the per-fragment lit
// mesh's vertex stage reduced to what the equation needs.
layout(location = 0) in vec3 a_Position;
layout(location = 1) in vec3 a_Normal;

uniform mat4 u_ModelMatrix;
uniform mat4 u_ViewProjectionMatrix;
uniform mat3 u_NormalMatrix;

out vec3 v_WorldPosition;
out vec3 v_WorldNormal;

void main() {
  vec4 world = u_ModelMatrix * vec4(a_Position, 1.0);
  gl_Position = u_ViewProjectionMatrix * world;
  v_WorldPosition = world.xyz;
  v_WorldNormal = u_NormalMatrix * a_Normal;
}
