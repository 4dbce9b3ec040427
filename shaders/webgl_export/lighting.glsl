// The lighting equation of the slides (LightLab's scene contract):
//   colour = Σ over lights [ k_a L_a + att (k_d L_d max(n·l, 0) + k_s L_s ${SPEC}) ]
uniform vec3 u_Ka;          // k_a, ambient reflection
uniform vec3 u_Kd;          // k_d, diffuse reflection
uniform vec3 u_Ks;          // k_s, specular reflection
uniform float u_Shininess;  // α
@if ENERGY
uniform float u_SpecularScale;  // energy normalisation of the highlight: ${SCALE}
@endif
uniform vec3 u_EyePosition;  // e, world space
// Each light's colours, point lights first, then directional ones.
uniform vec3 u_AmbientLight[${LIGHTS}];   // L_a
uniform vec3 u_LightColor[${LIGHTS}];     // L_d
uniform vec3 u_SpecularLight[${LIGHTS}];  // L_s
@if POINT
uniform vec3 u_LightPosition[${POINT_LIGHTS}];  // world space
@if ATTENUATION
uniform vec3 u_Attenuation[${POINT_LIGHTS}];    // a, b, c of att = 1/(a + b·d + c·d²)
@endif
@endif
@if DIRECTIONAL
uniform vec3 u_LightDirection[${DIRECTIONAL_LIGHTS}];  // from the surface towards the light
@endif

// normalize(x), but 0 for a zero vector instead of NaN.
vec3 safeNormalize(vec3 x) {
  float len2 = dot(x, x);
  return len2 > 1e-20 ? x * inversesqrt(len2) : vec3(0.0);
}
@if YOUR_FUNCTION_HERE

${YOUR_FUNCTION_LINE}
@endif

// One light's share at unit normal n, with unit l (towards the light), v (towards the eye).
vec3 lightShare(vec3 n, vec3 l, vec3 v, float att, vec3 La, vec3 Ld, vec3 Ls) {
  float nDotL = dot(n, l);
@if YOUR_SPECULAR
  float spec = ${YOUR_NAME}(n, l, v, u_Shininess);  // your function: ${SPEC}, 0 where n·l ≤ 0
@else
@if PHONG
  vec3 r = 2.0 * nDotL * n - l;   // r = 2(n·l)n − l
  float s = max(dot(r, v), 0.0);  // max(r·v, 0)
@else
  vec3 h = safeNormalize(l + v);  // h = (l + v)/|l + v|, Blinn's halfway vector
  float s = max(dot(n, h), 0.0);  // max(n·h, 0)
@endif
  // s^α, and no highlight where n·l ≤ 0 (the light is behind the surface).
  // s^0 = 1 and 0^α = 0 written out: GLSL leaves pow(0, 0) undefined.
  float spec = nDotL <= 0.0 ? 0.0 : u_Shininess <= 0.0 ? 1.0 : s > 0.0 ? pow(s, u_Shininess) : 0.0;
@endif
@if ENERGY
  spec *= u_SpecularScale;
@endif
  return u_Ka * La                           // k_a L_a
       + att * (u_Kd * Ld * max(nDotL, 0.0)  // att k_d L_d max(n·l, 0)
              + u_Ks * Ls * spec);           // att k_s L_s ${SPEC}
}

// The unclamped colour at world point p with (not yet unit) normal.
vec3 shade(vec3 p, vec3 normal) {
@if YOUR_NORMAL_AS_IS
  vec3 n = normal;  // your worldNormal's, as it is: it must have length 1
@else
  vec3 n = safeNormalize(normal);
@endif
  vec3 v = safeNormalize(u_EyePosition - p);  // v = (e − p)/|e − p|
  vec3 colour = vec3(0.0);
@if POINT
  for (int i = 0; i < ${POINT_LIGHTS}; i++) {  // i++: the form of loop WebGL 1 allows
    vec3 toLight = u_LightPosition[i] - p;
@if YOUR_ATTENUATED_LIGHT
    // Each term unattenuated (att = 1), then attenuated by your function.
    vec3 l = safeNormalize(toLight);
    colour += attenuatedLight(lightShare(n, l, v, 1.0, u_AmbientLight[i], vec3(0.0), vec3(0.0)),  // k_a L_a
                              lightShare(n, l, v, 1.0, vec3(0.0), u_LightColor[i], vec3(0.0)),  // k_d L_d max(n·l, 0)
                              lightShare(n, l, v, 1.0, vec3(0.0), vec3(0.0), u_SpecularLight[i]),  // k_s L_s ${SPEC}
                              u_Attenuation[i], length(toLight));
@else
@if ATTENUATION
@if YOUR_ATTENUATION_FACTOR
    float att = attenuationFactor(u_Attenuation[i], length(toLight));  // your function: 1/(a + b·d + c·d²)
@else
    float d = length(toLight);  // d = |P_light − p|
    vec3 abc = u_Attenuation[i];
    float denominator = abc.x + abc.y * d + abc.z * d * d;
    float att = denominator > 0.0 ? 1.0 / denominator : 0.0;  // 1/(a + b·d + c·d²)
@endif
@else
    float att = 1.0;  // every point light here has a, b, c = 1, 0, 0
@endif
@if YOUR_POINT_LIGHT_COLOR
    // k_a L_a + att k_d L_d max(n·l, 0) from your function, then the specular term.
    colour += pointLightColor(p, n, u_LightPosition[i], att * u_LightColor[i], u_AmbientLight[i], u_Kd, u_Ka) +
              lightShare(n, safeNormalize(toLight), v, att, vec3(0.0), vec3(0.0), u_SpecularLight[i]);
@else
    colour += lightShare(n, safeNormalize(toLight), v, att, u_AmbientLight[i], u_LightColor[i], u_SpecularLight[i]);
@endif
@endif
  }
@endif
@if DIRECTIONAL
  for (int i = 0; i < ${DIRECTIONAL_LIGHTS}; i++) {
    // Its colours come after the point lights': index ${POINT_LIGHTS} + i (WebGL 1 indexes
    // a fragment shader's uniform arrays only by the loop index and constants).
    colour += lightShare(n, safeNormalize(u_LightDirection[i]), v, 1.0, u_AmbientLight[${POINT_LIGHTS} + i],
                         u_LightColor[${POINT_LIGHTS} + i], u_SpecularLight[${POINT_LIGHTS} + i]);
  }
@endif
  return colour;
}
