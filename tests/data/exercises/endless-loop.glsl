// Never ends: alpha is never below -1.
float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  float s = 0.0;
  while (alpha > -1.0) {
    s += 0.001;
  }
  return s;
}
