// The contract's lighting equation (docs/scene-contract.md, "The
// equation"), the same arithmetic as core/src/shading.cpp. Included by
// phong.vert (per-vertex shading) and phong.frag (per-fragment shading).
//
// Each program is specialised (app/render/lighting_variant.hpp): what
// changes the code path is a compile-time constant, so there is no runtime
// branch on it, and the sum over the lights has a constant length.
//   LIGHTLAB_POINT_LIGHTS, LIGHTLAB_DIRECTIONAL_LIGHTS   how many of each; the
//       scene's lights arrive sorted by type (points first, then directional)
//   LIGHTLAB_LIGHTING_MODEL   LIGHTLAB_MODEL_PHONG or LIGHTLAB_MODEL_BLINN_PHONG
//   LIGHTLAB_TERMS            LIGHTLAB_TERM_ALL, or one term (the Teach tools)
//   LIGHTLAB_ENERGY_NORMALISED   defined: specular × u_SpecularScale
//   LIGHTLAB_PER_VERTEX       defined: the equation runs in phong.vert
// LIGHTLAB_MODEL_* and LIGHTLAB_TERM_* are made from the C++ enums
// (app/render/shader_constants.hpp); no integer of theirs is written here.

#if LIGHTLAB_POINT_LIGHTS > 0
struct PointLight {
  vec3 position;     // world space
  vec3 ambient;      // L_a
  vec3 diffuse;      // L_d
  vec3 specular;     // L_s
  vec3 attenuation;  // a, b, c of 1/(a + b d + c d^2)
};
uniform PointLight u_PointLights[LIGHTLAB_POINT_LIGHTS];
#endif

#if LIGHTLAB_DIRECTIONAL_LIGHTS > 0
struct DirectionalLight {
  vec3 direction;  // towards the light
  vec3 ambient;    // L_a
  vec3 diffuse;    // L_d
  vec3 specular;   // L_s
};
uniform DirectionalLight u_DirectionalLights[LIGHTLAB_DIRECTIONAL_LIGHTS];
#endif

uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Shininess;
#ifdef LIGHTLAB_ENERGY_NORMALISED
uniform float u_SpecularScale;  // the energy normalisation factor of u_Shininess
#endif
uniform vec3 u_EyePosition;

#if LIGHTLAB_TERMS == LIGHTLAB_TERM_ATTENUATION
// The light whose att the view shows (as a scalar in every channel), counted
// in the sorted order above; -1 for none.
uniform int u_TermLight;
#endif

// normalize(), but 0 instead of NaN for a zero vector (core's safeNormalize).
vec3 safeNormalize(vec3 v) {
  float len2 = dot(v, v);
  return len2 > 1e-20 ? v * inversesqrt(len2) : vec3(0.0);
}

// s^alpha with s^0 = 1 and 0^alpha = 0: GLSL's pow(0, 0) is undefined.
float specularPower(float s, float alpha) {
  if (alpha <= 0.0) return 1.0;
  return s > 0.0 ? pow(s, alpha) : 0.0;
}

// The functions below are the equation's parts under the names that the
// shader exercises (docs/exercise-format.md) replace with a student's code:
// keep their signatures, and keep shadePoint calling them.

// Phong's specular factor max(r.v, 0)^alpha for unit n (normal), l (to the
// light) and v (to the eye); 0 where n.l <= 0, the unlit side.
float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  float nDotL = dot(n, l);
  if (nDotL <= 0.0) return 0.0;
  vec3 r = 2.0 * nDotL * n - l;
  return specularPower(max(dot(r, v), 0.0), alpha);
}

// Blinn-Phong's max(n.h, 0)^alpha with the halfway vector h = (l+v)/|l+v|;
// 0 where n.l <= 0.
float blinnPhongTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  if (dot(n, l) <= 0.0) return 0.0;
  vec3 h = safeNormalize(l + v);
  return specularPower(max(dot(n, h), 0.0), alpha);
}

// 1/(a + b d + c d^2) for coefficients abc at distance d; 0 where the
// denominator is not positive.
float attenuationFactor(vec3 abc, float d) {
  float denominator = abc.x + abc.y * d + abc.z * d * d;
  return denominator > 0.0 ? 1.0 / denominator : 0.0;
}

// The ambient + diffuse colour of a point light at lightPosition at surface
// point p with unit normal n, as the slides' PointLightedCube vertex shader
// computes it: ka * ambientLight + kd * lightColor * max(n.l, 0).
// exercise-point-light replaces it; shadePoint calls it only in that
// exercise's programs (LIGHTLAB_EXERCISE_POINT_LIGHT), with the attenuation
// in lightColor, so that they draw what the shipped programs draw.
vec3 pointLightColor(vec3 p, vec3 n, vec3 lightPosition, vec3 lightColor, vec3 ambientLight, vec3 kd, vec3 ka) {
  vec3 l = safeNormalize(lightPosition - p);
  return ka * ambientLight + kd * lightColor * max(dot(n, l), 0.0);
}

// A point light's share at distance d from its ambient, diffuse and
// specular terms as computed without attenuation: the attenuation applies to
// the diffuse and specular terms only. exercise-attenuation replaces it;
// shadePoint calls it only in that exercise's programs
// (LIGHTLAB_EXERCISE_ATTENUATION).
vec3 attenuatedLight(vec3 ambient, vec3 diffuse, vec3 specular, vec3 abc, float d) {
  return ambient + attenuationFactor(abc, d) * (diffuse + specular);
}

// One light's share of the sum: unit n, l (to the light), v (to the eye),
// its attenuation att, its colours, and its place in the sorted order.
vec3 lightShare(vec3 n, vec3 l, vec3 v, float att, vec3 La, vec3 Ld, vec3 Ls, int index) {
  float nDotL = dot(n, l);
#if LIGHTLAB_LIGHTING_MODEL == LIGHTLAB_MODEL_PHONG
  float spec = specularTerm(n, l, v, u_Shininess);
#else
  float spec = blinnPhongTerm(n, l, v, u_Shininess);
#endif
#ifdef LIGHTLAB_ENERGY_NORMALISED
  spec *= u_SpecularScale;
#endif
  vec3 ambient = u_Ka * La;
  vec3 diffuse = att * (u_Kd * Ld * max(nDotL, 0.0));
  vec3 specular = att * (u_Ks * Ls * spec);
#if LIGHTLAB_TERMS == LIGHTLAB_TERM_AMBIENT
  return ambient;
#elif LIGHTLAB_TERMS == LIGHTLAB_TERM_DIFFUSE
  return diffuse;
#elif LIGHTLAB_TERMS == LIGHTLAB_TERM_SPECULAR
  return specular;
#elif LIGHTLAB_TERMS == LIGHTLAB_TERM_ATTENUATION
  return index == u_TermLight ? vec3(att) : vec3(0.0);
#else
  return ambient + diffuse + specular;
#endif
}

#if LIGHTLAB_POINT_LIGHTS > 0
// Point light i's share at world point p.
vec3 pointLightShare(int i, vec3 p, vec3 n, vec3 v) {
  vec3 toLight = u_PointLights[i].position - p;
  vec3 l = safeNormalize(toLight);
  float att = attenuationFactor(u_PointLights[i].attenuation, length(toLight));
#if defined(LIGHTLAB_EXERCISE_POINT_LIGHT)
  // The exercise's programs: ambient + diffuse from pointLightColor, the
  // specular term as always (lightShare of the specular colour alone).
  return pointLightColor(p, n, u_PointLights[i].position, att * u_PointLights[i].diffuse, u_PointLights[i].ambient,
                         u_Kd, u_Ka) +
         lightShare(n, l, v, att, vec3(0.0), vec3(0.0), u_PointLights[i].specular, i);
#elif defined(LIGHTLAB_EXERCISE_ATTENUATION)
  // The exercise's programs: each term unattenuated (lightShare of one
  // colour alone, att 1), attenuated by attenuatedLight.
  return attenuatedLight(lightShare(n, l, v, 1.0, u_PointLights[i].ambient, vec3(0.0), vec3(0.0), i),
                         lightShare(n, l, v, 1.0, vec3(0.0), u_PointLights[i].diffuse, vec3(0.0), i),
                         lightShare(n, l, v, 1.0, vec3(0.0), vec3(0.0), u_PointLights[i].specular, i),
                         u_PointLights[i].attenuation, length(toLight));
#else
  return lightShare(n, l, v, att, u_PointLights[i].ambient, u_PointLights[i].diffuse, u_PointLights[i].specular, i);
#endif
}
#endif

#if LIGHTLAB_DIRECTIONAL_LIGHTS > 0
// Directional light i's share (unattenuated).
vec3 directionalLightShare(int i, vec3 n, vec3 v) {
  vec3 l = safeNormalize(u_DirectionalLights[i].direction);
  return lightShare(n, l, v, 1.0, u_DirectionalLights[i].ambient, u_DirectionalLights[i].diffuse,
                    u_DirectionalLights[i].specular, LIGHTLAB_POINT_LIGHTS + i);
}
#endif

#if LIGHTLAB_POINT_LIGHTS + LIGHTLAB_DIRECTIONAL_LIGHTS > 8
#error "shadePoint sums at most 8 lights (kMaxLights)"
#endif

// The unclamped sum over lights at world point p with (not necessarily unit)
// normal. The loop over the lights is written out, one call per light with a
// constant index, each behind its count: a constant-bound loop that the
// compiler need not decide to unroll (llvmpipe's frame time with the 8-light
// loop as a GLSL for loop varied between 1.0 and 1.9 times the minimal
// shader's from run to run; written out, it stays at about 1.0).
vec3 shadePoint(vec3 p, vec3 normal) {
#if defined(LIGHTLAB_EXERCISE_NORMAL_AS_IS) && defined(LIGHTLAB_PER_VERTEX)
  // exercise-normal-matrix: the student's worldNormal must return a unit
  // normal, so nothing here repairs one that is not.
  vec3 n = normal;
#else
  vec3 n = safeNormalize(normal);
#endif
  vec3 v = safeNormalize(u_EyePosition - p);
  vec3 sum = vec3(0.0);
#if LIGHTLAB_POINT_LIGHTS > 0
  sum += pointLightShare(0, p, n, v);
#endif
#if LIGHTLAB_POINT_LIGHTS > 1
  sum += pointLightShare(1, p, n, v);
#endif
#if LIGHTLAB_POINT_LIGHTS > 2
  sum += pointLightShare(2, p, n, v);
#endif
#if LIGHTLAB_POINT_LIGHTS > 3
  sum += pointLightShare(3, p, n, v);
#endif
#if LIGHTLAB_POINT_LIGHTS > 4
  sum += pointLightShare(4, p, n, v);
#endif
#if LIGHTLAB_POINT_LIGHTS > 5
  sum += pointLightShare(5, p, n, v);
#endif
#if LIGHTLAB_POINT_LIGHTS > 6
  sum += pointLightShare(6, p, n, v);
#endif
#if LIGHTLAB_POINT_LIGHTS > 7
  sum += pointLightShare(7, p, n, v);
#endif
#if LIGHTLAB_DIRECTIONAL_LIGHTS > 0
  sum += directionalLightShare(0, n, v);
#endif
#if LIGHTLAB_DIRECTIONAL_LIGHTS > 1
  sum += directionalLightShare(1, n, v);
#endif
#if LIGHTLAB_DIRECTIONAL_LIGHTS > 2
  sum += directionalLightShare(2, n, v);
#endif
#if LIGHTLAB_DIRECTIONAL_LIGHTS > 3
  sum += directionalLightShare(3, n, v);
#endif
#if LIGHTLAB_DIRECTIONAL_LIGHTS > 4
  sum += directionalLightShare(4, n, v);
#endif
#if LIGHTLAB_DIRECTIONAL_LIGHTS > 5
  sum += directionalLightShare(5, n, v);
#endif
#if LIGHTLAB_DIRECTIONAL_LIGHTS > 6
  sum += directionalLightShare(6, n, v);
#endif
#if LIGHTLAB_DIRECTIONAL_LIGHTS > 7
  sum += directionalLightShare(7, n, v);
#endif
  return sum;
}
