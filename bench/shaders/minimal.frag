// Bench only (frame_time_bench's "minimal" column): the contract's equation,
// Phong with point lights, written by hand for the measurement: one loop
// over LIGHTLAB_POINT_LIGHTS (a compile-time constant), no term mask, no
// light-type or model branches, no guards beyond the equation's own n.l test.
// It is the floor the shipped, specialised program is measured against.
struct PointLight {
  vec3 position;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  vec3 attenuation;
};
uniform PointLight u_PointLights[LIGHTLAB_POINT_LIGHTS];
uniform vec3 u_Ka;
uniform vec3 u_Kd;
uniform vec3 u_Ks;
uniform float u_Shininess;
uniform vec3 u_EyePosition;

in vec3 v_WorldPosition;
in vec3 v_WorldNormal;
out vec4 o_Color;

void main() {
  vec3 n = normalize(v_WorldNormal);
  vec3 v = normalize(u_EyePosition - v_WorldPosition);
  vec3 sum = vec3(0.0);
  for (int i = 0; i < LIGHTLAB_POINT_LIGHTS; ++i) {
    vec3 toLight = u_PointLights[i].position - v_WorldPosition;
    float d = length(toLight);
    vec3 l = toLight / d;
    vec3 abc = u_PointLights[i].attenuation;
    float att = 1.0 / (abc.x + abc.y * d + abc.z * d * d);
    float nDotL = dot(n, l);
    float spec = nDotL > 0.0 ? pow(max(dot(reflect(-l, n), v), 0.0), u_Shininess) : 0.0;
    sum += u_Ka * u_PointLights[i].ambient +
           att * (u_Kd * u_PointLights[i].diffuse * max(nDotL, 0.0) + u_Ks * u_PointLights[i].specular * spec);
  }
  o_Color = vec4(clamp(sum, 0.0, 1.0), 1.0);
}
