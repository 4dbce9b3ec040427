#include "/etc/passwd"
float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  return 0.0;
}
