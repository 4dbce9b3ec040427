#include "export/webgl_page.hpp"

#include "export/page_template.hpp"
#include "render/lighting_variant.hpp"

#include "lightlab/scene_link.hpp"
#include "lightlab/shading.hpp"
#include "lightlab/transform.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <span>

namespace lightlab {

static_assert(std::endian::native == std::endian::little,
              "the page reads the meshes' bytes as a little-endian Float32Array, as every browser's is");

std::optional<WebglPageTemplates> loadWebglPageTemplates(const ShaderFileSource& source, std::string* error) {
  WebglPageTemplates t;
  for (const auto& [name, text] : {std::pair{"webgl_export/page.html", &t.page},
                                   {"webgl_export/lit.vert", &t.vertex},
                                   {"webgl_export/lit.frag", &t.fragment},
                                   {"webgl_export/lighting.glsl", &t.lighting}}) {
    std::optional<std::string> read = source.read(name);
    if (!read) {
      *error = std::string("shader file '") + name + "' not found";
      return std::nullopt;
    }
    *text = std::move(*read);
  }
  return t;
}

namespace {

// The shortest text that reads back as the same float, as JavaScript and
// GLSL both parse it ("0.2", not "0.200000003"); never "-0".
std::string number(float x) {
  if (x == 0.0f) {
    return "0";
  }
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  return ec == std::errc() ? std::string(buffer, end) : "0";
}

std::string numbers(std::span<const float> values) {
  std::string s;
  for (std::size_t i = 0; i < values.size(); ++i) {
    s += (i ? ", " : "") + number(values[i]);
  }
  return s;
}

std::string vec3Text(const glm::vec3& v) {
  return numbers(std::span<const float>(&v.x, 3));
}

// Column-major, as uniformMatrix4fv and uniformMatrix3fv take them (and as glm stores them).
template <typename Matrix>
std::string matrixText(const Matrix& m) {
  return numbers(std::span<const float>(&m[0][0], sizeof(Matrix) / sizeof(float)));
}

template <typename T>
std::string base64Of(const std::vector<T>& values) {
  return encodeBase64(std::string_view(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)));
}

// Text for an HTML title or comment: no markup, and no "--" to end a comment.
std::string plainText(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<' || c == '>' || c == '&' || (c == '-' && !out.empty() && out.back() == '-')) {
      out += c == '-' ? ' ' : '_';
    } else {
      out += c;
    }
  }
  return out;
}

std::string countOf(int n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

std::string meshData(const ExportMesh& m) {
  std::vector<float> positions, normals;
  for (std::size_t i = 0; i < m.mesh.positions.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      positions.push_back(m.mesh.positions[i][c]);
      normals.push_back(m.mesh.normals[i][c]);
    }
  }
  std::vector<std::uint16_t> indices(m.mesh.indices.begin(), m.mesh.indices.end());
  return "  {  // " + plainText(m.name) + ": " + std::to_string(m.mesh.positions.size()) + " vertices\n" +
         "    triangles: " + std::to_string(m.mesh.triangleCount()) + ",\n    positions: '" + base64Of(positions) +
         "',\n    normals: '" + base64Of(normals) + "',\n    indices: '" + base64Of(indices) + "',\n  },\n";
}

}  // namespace

WebglPage makeWebglPage(const WebglPageInput& input, const WebglPageTemplates& templates) {
  WebglPage page;
  const Scene& scene = input.scene;

  // Refusals first: nothing is made of a scene the page cannot draw.
  std::size_t allVertices = 0;
  for (std::size_t k = 0; k < input.meshes.size(); ++k) {
    const std::size_t vertices = input.meshes[k].mesh.positions.size();
    allVertices += vertices;
    if (vertices > kMaxExportMeshVertices) {
      const auto user = std::find(input.objectMeshes.begin(), input.objectMeshes.end(), k);
      const std::string where = user == input.objectMeshes.end()
                                    ? ""
                                    : "objects[" + std::to_string(user - input.objectMeshes.begin()) + "]: ";
      page.errors.push_back(where + input.meshes[k].name + ": " + std::to_string(vertices) +
                            " vertices; an exported page draws at most " + std::to_string(kMaxExportMeshVertices) +
                            " per mesh (16-bit indices, which WebGL 1 draws without an extension)");
    }
  }
  if (allVertices > kMaxExportVertices) {
    page.errors.push_back("the scene's meshes have " + std::to_string(allVertices) +
                          " vertices in all; an exported page holds at most " + std::to_string(kMaxExportVertices));
  }
  std::string objects;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const glm::mat4 model = o.modelMatrix();
    const std::optional<NormalMatrix> normal = normalMatrixOf(model);
    const std::size_t mesh = i < input.objectMeshes.size() ? input.objectMeshes[i] : input.meshes.size();
    if (!normal) {
      page.errors.push_back("objects[" + std::to_string(i) +
                            "]: the model matrix is singular (a zero scale?); it has no normal matrix");
      continue;
    }
    if (mesh >= input.meshes.size()) {
      page.errors.push_back("objects[" + std::to_string(i) + "]: no mesh given for it");
      continue;
    }
    const Material& m = o.material;
    objects += "  {  // objects[" + std::to_string(i) + "]: " + plainText(input.meshes[mesh].name) + "\n";
    objects += "    mesh: " + std::to_string(mesh) + ",\n";
    objects += "    u_ModelMatrix: [" + matrixText(model) + "],\n";
    objects += "    u_NormalMatrix: [" + matrixText(normal->m) + "],\n";
    objects += "    u_Ka: [" + vec3Text(m.ka) + "], u_Kd: [" + vec3Text(m.kd) + "], u_Ks: [" + vec3Text(m.ks) +
               "], u_Shininess: " + number(m.shininess) + ",\n";
    if (scene.lighting.normalisation != SpecularNormalisation::None) {
      objects += "    u_SpecularScale: " +
                 number(specularScaleFor(scene.lighting.model, scene.lighting.normalisation, m.shininess)) + ",\n";
    }
    objects += "  },\n";
  }
  if (!page.ok()) {
    return page;
  }

  // The lights in the order the shaders sum them: point lights, then directional ones.
  const LightingVariant variant = lightingVariantFor(scene.lighting, scene.lights);
  const LightUploadOrder order = lightUploadOrder(scene.lights);
  bool attenuated = false;
  std::string orderText, ambient, diffuse, specular, positions, attenuations, directions;
  const auto append = [](std::string& list, const glm::vec3& v) { list += (list.empty() ? "" : ", ") + vec3Text(v); };
  for (const int index : order) {
    const Light& l = scene.lights[static_cast<std::size_t>(index)];
    const bool point = l.type == LightType::Point;
    orderText += (orderText.empty() ? "" : ", ") + std::string("lights[") + std::to_string(index) + "] (" +
                 (point ? "point" : "directional") + ")";
    append(ambient, l.ambient);
    append(diffuse, l.diffuse);
    append(specular, l.specular);
    if (point) {
      append(positions, l.position);
      append(attenuations, l.attenuation);
      attenuated = attenuated || l.attenuation != glm::vec3(1.0f, 0.0f, 0.0f);
    } else {
      append(directions, l.direction);
    }
  }
  std::string lightUniforms = "  // " + orderText + "\n";
  lightUniforms += "  u_AmbientLight: [" + ambient + "],  // L_a\n";
  lightUniforms += "  u_LightColor: [" + diffuse + "],  // L_d\n";
  lightUniforms += "  u_SpecularLight: [" + specular + "],  // L_s\n";
  if (variant.pointLights > 0) {
    lightUniforms += "  u_LightPosition: [" + positions + "],\n";
  }
  if (attenuated) {
    lightUniforms += "  u_Attenuation: [" + attenuations + "],  // a, b, c\n";
  }
  if (variant.directionalLights > 0) {
    lightUniforms += "  u_LightDirection: [" + directions + "],\n";
  }

  const bool phong = scene.lighting.model == LightingModel::Phong;
  const bool perVertex = scene.lighting.shading == ShadingMode::Vertex;
  const bool frame = scene.camera.frame && !input.sceneBounds.empty();
  TemplateValues values;
  values.flags = {{"PER_VERTEX", perVertex},
                  {"PHONG", phong},
                  {"ENERGY", scene.lighting.normalisation != SpecularNormalisation::None},
                  {"POINT", variant.pointLights > 0},
                  {"DIRECTIONAL", variant.directionalLights > 0},
                  {"ATTENUATION", attenuated},
                  {"FRAME", frame}};
  values.text = {{"SPEC", phong ? "max(r·v, 0)^α" : "max(n·h, 0)^α"},
                 {"SCALE", phong ? "(α + 2)/(2π)" : "(α + 8)/(8π)"},
                 {"LIGHTS", std::to_string(variant.pointLights + variant.directionalLights)},
                 {"POINT_LIGHTS", std::to_string(variant.pointLights)},
                 {"DIRECTIONAL_LIGHTS", std::to_string(variant.directionalLights)},
                 {"FRAGMENT_NOTE", perVertex ? "the colour the vertex shader lit, interpolated across the triangle."
                                             : "the lighting equation at each pixel (per-fragment shading)."}};
  const auto expand = [&](const char* name, const std::string& text) {
    ExpandedTemplate e = expandTemplate(name, text, values);
    if (!e.ok()) {
      page.errors.push_back(e.error);
    }
    while (!e.text.empty() && e.text.back() == '\n') {
      e.text.pop_back();  // the caller's template puts the line break after it
    }
    return e.text;
  };
  values.text["LIGHTING"] = expand("lighting.glsl", templates.lighting);
  page.vertexShader = expand("lit.vert", templates.vertex);
  page.fragmentShader = expand("lit.frag", templates.fragment);

  const Camera& c = scene.camera;
  const float radius = std::max(0.5f * glm::length(input.sceneBounds.extent()), 1e-6f);
  std::string meshes;
  for (const ExportMesh& m : input.meshes) {
    meshes += meshData(m);
  }
  std::string lightCounts = variant.pointLights > 0 ? countOf(variant.pointLights, "point light") : "";
  if (variant.directionalLights > 0) {
    lightCounts += (lightCounts.empty() ? "" : ", ") + countOf(variant.directionalLights, "directional light");
  }
  const std::string summary = std::string(phong ? "Phong" : "Blinn-Phong") +
                              (perVertex ? ", lit per vertex" : ", lit per fragment") + "; " + lightCounts + "; " +
                              countOf(static_cast<int>(scene.objects.size()), "object") + ".";
  values.text = {{"TITLE", plainText(input.title)},
                 {"SUMMARY", summary},
                 {"VERTEX_SHADER", page.vertexShader},
                 {"FRAGMENT_SHADER", page.fragmentShader},
                 {"BACKGROUND", vec3Text(scene.background)},
                 {"EYE", vec3Text(c.eye)},
                 {"TARGET", vec3Text(c.target)},
                 {"UP", vec3Text(c.up)},
                 {"FOVY", number(c.fovyDeg)},
                 {"NEAR", number(c.nearPlane)},
                 {"FAR", number(c.farPlane)},
                 {"CENTRE", vec3Text(input.sceneBounds.centre())},
                 {"RADIUS", number(radius)},
                 {"LIGHT_UNIFORMS", lightUniforms.substr(0, lightUniforms.size() - 1)},
                 {"OBJECTS", objects.substr(0, objects.size() - 1)},
                 {"MESHES", meshes.substr(0, meshes.size() - 1)}};
  std::string html = expand("page.html", templates.page);
  if (page.ok()) {
    page.html = std::move(html) + "\n";
  } else {
    page.vertexShader.clear();
    page.fragmentShader.clear();
  }
  return page;
}

}  // namespace lightlab
