// The benchmark's floor: the same geometry and matrices as phong.vert with
// no lighting at all, so lighting / pass-through is the cost of our equation.
layout(location = 0) in vec3 a_Position;

uniform mat4 u_ModelMatrix;
uniform mat4 u_ViewProjectionMatrix;

void main() { gl_Position = u_ViewProjectionMatrix * (u_ModelMatrix * vec4(a_Position, 1.0)); }
