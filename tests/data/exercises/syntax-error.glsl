// A missing semicolon on line 4.
float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  vec3 r = reflect(-l, n);
  float rDotV = max(dot(r, v), 0.0)
  return pow(rDotV, alpha);
}
