// Unlit geometry: light markers, vector arrows, the benchmark's pass-through.
layout(location = 0) in vec3 a_Position;

uniform mat4 u_MvpMatrix;

void main() { gl_Position = u_MvpMatrix * vec4(a_Position, 1.0); }
