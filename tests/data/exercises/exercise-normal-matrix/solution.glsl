// The normal matrix: the inverse transpose of M's upper 3x3, then unit length.
vec3 worldNormal(mat4 modelMatrix, vec3 normal) {
  mat3 normalMatrix = transpose(inverse(mat3(modelMatrix)));
  return normalize(normalMatrix * normal);
}
