vec3 worldNormal(mat4 modelMatrix, vec3 normal) {
  return normalize(mat3(modelMatrix) * normal);
}
