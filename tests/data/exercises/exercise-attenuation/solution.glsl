// Attenuation weakens the light's diffuse and specular terms, not the ambient.
vec3 attenuatedLight(vec3 ambient, vec3 diffuse, vec3 specular, vec3 abc, float d) {
  float att = 1.0 / (abc.x + abc.y * d + abc.z * d * d);
  return ambient + att * (diffuse + specular);
}
