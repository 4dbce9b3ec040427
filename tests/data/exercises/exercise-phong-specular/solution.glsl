// Phong: max(r.v, 0)^alpha, none on the unlit side.
float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  if (dot(n, l) <= 0.0) {
    return 0.0;
  }
  vec3 r = reflect(-l, n);
  float rDotV = max(dot(r, v), 0.0);
  return rDotV > 0.0 ? pow(rDotV, alpha) : 0.0;
}
