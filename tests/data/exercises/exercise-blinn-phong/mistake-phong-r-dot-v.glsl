float blinnPhongTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  if (dot(n, l) <= 0.0) {
    return 0.0;
  }
  float rDotV = max(dot(reflect(-l, n), v), 0.0);
  return rDotV > 0.0 ? pow(rDotV, alpha) : 0.0;
}
