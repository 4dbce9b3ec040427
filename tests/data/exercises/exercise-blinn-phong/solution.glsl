// Blinn-Phong: max(n.h, 0)^alpha with the unit halfway vector.
float blinnPhongTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  if (dot(n, l) <= 0.0) {
    return 0.0;
  }
  vec3 h = normalize(l + v);
  float nDotH = max(dot(n, h), 0.0);
  return nDotH > 0.0 ? pow(nDotH, alpha) : 0.0;
}
