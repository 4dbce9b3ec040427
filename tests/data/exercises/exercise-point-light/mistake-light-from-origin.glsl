vec3 pointLightColor(vec3 p, vec3 n, vec3 lightPosition, vec3 lightColor, vec3 ambientLight, vec3 kd, vec3 ka) {
  vec3 l = normalize(lightPosition);
  return ka * ambientLight + kd * lightColor * max(dot(n, l), 0.0);
}
