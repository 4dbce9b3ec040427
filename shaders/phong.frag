// Lit mesh, fragment stage.
#include "lighting.glsl"
#if LIGHTLAB_TERMS == LIGHTLAB_TERM_ATTENUATION
#include "heat_map.glsl"
#endif

#ifdef LIGHTLAB_PER_VERTEX
in vec3 v_Color;
#else
in vec3 v_WorldPosition;
in vec3 v_WorldNormal;
#endif

out vec4 o_Color;

void main() {
#ifdef LIGHTLAB_PER_VERTEX
  vec3 color = v_Color;
#else
  vec3 color = shadePoint(v_WorldPosition, v_WorldNormal);
#endif
#if LIGHTLAB_TERMS == LIGHTLAB_TERM_ATTENUATION
  color = heatMap(color.r);
#endif
  // The contract clamps to [0,1] before the 8-bit write; no gamma.
  o_Color = vec4(clamp(color, 0.0, 1.0), 1.0);
}
