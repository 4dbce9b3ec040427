vec3 worldNormal(mat4 modelMatrix, vec3 normal) {
  return transpose(inverse(mat3(modelMatrix))) * normal;
}
