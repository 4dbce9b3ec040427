// A perceptually ordered colour ramp for scalar views (attenuation, the
// difference view): black, blue, magenta, orange, yellow, white as t goes
// 0 → 1 (an "inferno"-like ramp, so it reads on a projector and in grey).
vec3 heatMap(float t) {
  t = clamp(t, 0.0, 1.0);
  const vec3 c0 = vec3(0.0, 0.0, 0.0);
  const vec3 c1 = vec3(0.12, 0.05, 0.45);
  const vec3 c2 = vec3(0.6, 0.1, 0.55);
  const vec3 c3 = vec3(0.95, 0.4, 0.15);
  const vec3 c4 = vec3(1.0, 0.85, 0.2);
  const vec3 c5 = vec3(1.0, 1.0, 1.0);
  float s = t * 5.0;
  if (s < 1.0) return mix(c0, c1, s);
  if (s < 2.0) return mix(c1, c2, s - 1.0);
  if (s < 3.0) return mix(c2, c3, s - 2.0);
  if (s < 4.0) return mix(c3, c4, s - 3.0);
  return mix(c4, c5, s - 4.0);
}
