float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  if (dot(n, l) <= 0.0) {
    return 0.0;
  }
  vec3 r = reflect(-l, n);
  return max(pow(dot(r, v), alpha), 0.0);
}
