// The contract's lighting equation (docs/scene-contract.md, "The
// equation"), the same arithmetic as core/src/shading.cpp. Included by
// phong.vert (per-vertex shading) and phong.frag (per-fragment shading).
//
// LIGHTLAB_MAX_LIGHTS, LIGHTLAB_LIGHT_*, LIGHTLAB_MODEL_* and LIGHTLAB_TERM_*
// are #defines that the C++ side makes from its enums
// (app/render/shader_constants.hpp); no integer of theirs is written here.

struct Light {
  int type;
  vec3 position;     // world space, point lights
  vec3 direction;    // towards the light, directional lights
  vec3 ambient;      // L_a
  vec3 diffuse;      // L_d
  vec3 specular;     // L_s
  vec3 attenuation;  // a, b, c of 1/(a + b d + c d^2)
};

uniform Light u_Lights[LIGHTLAB_MAX_LIGHTS];
uniform int u_LightCount;
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Shininess;
uniform float u_SpecularScale;  // 1, or the energy normalisation factor
uniform int u_LightingModel;
uniform vec3 u_EyePosition;

#ifdef LIGHTLAB_TERM_MASK
// Term isolation (the viewer's Teach tools), compiled only into the
// programs that need it, so the default programs stay exactly as they are.
// LIGHTLAB_TERM_ATTENUATION shows att of light u_TermLight, as a scalar in
// every channel.
uniform int u_TermMask;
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

// The unclamped sum over lights at world point p with (not necessarily unit) normal.
vec3 shadePoint(vec3 p, vec3 normal) {
  vec3 n = safeNormalize(normal);
  vec3 v = safeNormalize(u_EyePosition - p);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < u_LightCount; ++i) {
    Light light = u_Lights[i];
    vec3 l;
    float att;
    if (light.type == LIGHTLAB_LIGHT_POINT) {
      vec3 toLight = light.position - p;
      l = safeNormalize(toLight);
      att = attenuationFactor(light.attenuation, length(toLight));
    } else {
      l = safeNormalize(light.direction);
      att = 1.0;
    }
    float nDotL = dot(n, l);
    float spec = u_LightingModel == LIGHTLAB_MODEL_PHONG ? specularTerm(n, l, v, u_Shininess)
                                                         : blinnPhongTerm(n, l, v, u_Shininess);
    vec3 ambient = u_Ka * light.ambient;
    vec3 diffuse = att * (u_Kd * light.diffuse * max(nDotL, 0.0));
    vec3 specular = att * (u_Ks * light.specular * (spec * u_SpecularScale));
#ifdef LIGHTLAB_TERM_MASK
    if (u_TermMask == LIGHTLAB_TERM_AMBIENT) {
      sum += ambient;
    } else if (u_TermMask == LIGHTLAB_TERM_DIFFUSE) {
      sum += diffuse;
    } else if (u_TermMask == LIGHTLAB_TERM_SPECULAR) {
      sum += specular;
    } else if (u_TermMask == LIGHTLAB_TERM_ATTENUATION) {
      sum += i == u_TermLight ? vec3(att) : vec3(0.0);
    } else {
      sum += ambient + diffuse + specular;
    }
#else
    sum += ambient + diffuse + specular;
#endif
  }
  return sum;
}
