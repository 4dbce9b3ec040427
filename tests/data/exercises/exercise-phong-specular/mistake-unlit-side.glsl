float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  vec3 r = reflect(-l, n);
  float rDotV = max(dot(r, v), 0.0);
  return rDotV > 0.0 ? pow(rDotV, alpha) : 0.0;
}
