// The difference view: |A − B| of two renders of the same scene (Phong and
// Blinn-Phong), the largest channel difference shown as a heat map.
#include "heat_map.glsl"

in vec2 v_TexCoord;

uniform sampler2D u_ImageA;
uniform sampler2D u_ImageB;
uniform float u_Gain;  // 1: full ramp at a difference of 1 (255/255)

out vec4 o_Color;

void main() {
  vec3 d = abs(texture(u_ImageA, v_TexCoord).rgb - texture(u_ImageB, v_TexCoord).rgb);
  float m = max(d.r, max(d.g, d.b));
  o_Color = vec4(heatMap(m * u_Gain), 1.0);
}
