#include "export/webgl_page.hpp"

#include "export/page_template.hpp"
#include "render/lighting_variant.hpp"

#include "lightlab/image_comparison.hpp"
#include "lightlab/scene_link.hpp"
#include "lightlab/shading.hpp"
#include "lightlab/transform.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>

namespace lightlab {

static_assert(std::endian::native == std::endian::little,
              "the page reads the meshes' bytes as a little-endian Float32Array, as every browser's is");

std::optional<WebglPageTemplates> loadWebglPageTemplates(const ShaderFileSource& source, std::string* error) {
  WebglPageTemplates t;
  for (const auto& [name, text] : {std::pair{"webgl_export/page.html", &t.page},
                                   {"webgl_export/lit.vert", &t.vertex},
                                   {"webgl_export/lit.frag", &t.fragment},
                                   {"webgl_export/lighting.glsl", &t.lighting},
                                   {"webgl_export/check.js", &t.check}}) {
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
  // The fewest significant digits that read back as x (std::to_chars for
  // floats would do this, but Emscripten 3.1.6's libc++ has none: the page
  // compiles this file too).
  char buffer[32];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, static_cast<double>(x));
    if (std::strtof(buffer, nullptr) == x) {
      break;
    }
  }
  return buffer;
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

// `text` (the template `name`) expanded, without its last line break (the
// caller's template puts the line break after it); its error into `errors`.
std::string expanded(const char* name, const std::string& text, const TemplateValues& values,
                     std::vector<std::string>& errors) {
  ExpandedTemplate e = expandTemplate(name, text, values);
  if (!e.ok()) {
    errors.push_back(e.error);
  }
  while (!e.text.empty() && e.text.back() == '\n') {
    e.text.pop_back();
  }
  return e.text;
}

// The part of a page that one scene makes: its objects' and lights' numbers
// and its two shaders, specialised to it (and, in a starter, calling the
// student's function in place of the seam's).
struct SceneCode {
  std::string objects;
  std::string lightUniforms;
  std::string vertexShader;
  std::string fragmentShader;
  bool energy = false;
};

// The flags of the student's function (the seam) for a scene lit by `variant`.
void seamValues(TemplateValues& values, const ExerciseSeam* seam, const Scene& scene) {
  const std::string_view name = seam != nullptr ? seam->name : "";
  const bool phong = scene.lighting.model == LightingModel::Phong;
  values.flags["YOUR_SPECULAR"] = (name == "specularTerm" && phong) || (name == "blinnPhongTerm" && !phong);
  values.flags["YOUR_ATTENUATION_FACTOR"] = name == "attenuationFactor";
  values.flags["YOUR_ATTENUATED_LIGHT"] = name == "attenuatedLight";
  values.flags["YOUR_POINT_LIGHT_COLOR"] = name == "pointLightColor";
  values.flags["YOUR_WORLD_NORMAL"] = name == "worldNormal";
  values.flags["YOUR_NORMAL_AS_IS"] = name == "worldNormal" && scene.lighting.shading == ShadingMode::Vertex;
  values.flags["YOUR_FUNCTION_HERE"] = seam != nullptr && name != "worldNormal";
  values.text["YOUR_NAME"] = std::string(name);
  values.text["YOUR_FUNCTION_LINE"] = std::string(kYourFunctionLine);
}

SceneCode sceneCode(const Scene& scene, const std::vector<std::size_t>& objectMeshes,
                    const std::vector<ExportMesh>& meshes, const WebglPageTemplates& templates,
                    const ExerciseSeam* seam, std::vector<std::string>& errors) {
  SceneCode code;
  code.energy = scene.lighting.normalisation != SpecularNormalisation::None;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const glm::mat4 model = o.modelMatrix();
    const std::optional<NormalMatrix> normal = normalMatrixOf(model);
    const std::size_t mesh = i < objectMeshes.size() ? objectMeshes[i] : meshes.size();
    if (!normal) {
      errors.push_back("objects[" + std::to_string(i) +
                       "]: the model matrix is singular (a zero scale?); it has no normal matrix");
      continue;
    }
    if (mesh >= meshes.size()) {
      errors.push_back("objects[" + std::to_string(i) + "]: no mesh given for it");
      continue;
    }
    const Material& m = o.material;
    std::string& objects = code.objects;
    objects += "  {  // objects[" + std::to_string(i) + "]: " + plainText(meshes[mesh].name) + "\n";
    objects += "    mesh: " + std::to_string(mesh) + ",\n";
    objects += "    u_ModelMatrix: [" + matrixText(model) + "],\n";
    objects += "    u_NormalMatrix: [" + matrixText(normal->m) + "],\n";
    objects += "    u_Ka: [" + vec3Text(m.ka) + "], u_Kd: [" + vec3Text(m.kd) + "], u_Ks: [" + vec3Text(m.ks) +
               "], u_Shininess: " + number(m.shininess) + ",\n";
    if (code.energy) {
      objects += "    u_SpecularScale: " +
                 number(specularScaleFor(scene.lighting.model, scene.lighting.normalisation, m.shininess)) + ",\n";
    }
    objects += "  },\n";
  }
  if (!errors.empty()) {
    return code;
  }

  // The lights in the order the shaders sum them: point lights, then directional ones.
  const LightingVariant variant = lightingVariantFor(scene.lighting, scene.lights);
  const LightUploadOrder order = lightUploadOrder(scene.lights);
  const std::string_view seamName = seam != nullptr ? seam->name : "";
  // The student's attenuation functions are called with every point light's a, b, c.
  bool attenuated = seamName == "attenuatedLight" || seamName == "attenuationFactor";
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
  attenuated = attenuated && variant.pointLights > 0;
  std::string& lightUniforms = code.lightUniforms;
  lightUniforms = "  // " + orderText + "\n";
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
  lightUniforms.pop_back();
  code.objects.pop_back();

  const bool phong = scene.lighting.model == LightingModel::Phong;
  const bool perVertex = scene.lighting.shading == ShadingMode::Vertex;
  TemplateValues values;
  values.flags = {{"PER_VERTEX", perVertex},
                  {"PHONG", phong},
                  {"ENERGY", code.energy},
                  {"POINT", variant.pointLights > 0},
                  {"DIRECTIONAL", variant.directionalLights > 0},
                  {"ATTENUATION", attenuated}};
  values.text = {{"SPEC", phong ? "max(r·v, 0)^α" : "max(n·h, 0)^α"},
                 {"SCALE", phong ? "(α + 2)/(2π)" : "(α + 8)/(8π)"},
                 {"LIGHTS", std::to_string(variant.pointLights + variant.directionalLights)},
                 {"POINT_LIGHTS", std::to_string(variant.pointLights)},
                 {"DIRECTIONAL_LIGHTS", std::to_string(variant.directionalLights)},
                 {"FRAGMENT_NOTE", perVertex ? "the colour the vertex shader lit, interpolated across the triangle."
                                             : "the lighting equation at each pixel (per-fragment shading)."}};
  seamValues(values, seam, scene);
  values.text["LIGHTING"] = expanded("lighting.glsl", templates.lighting, values, errors);
  code.vertexShader = expanded("lit.vert", templates.vertex, values, errors);
  code.fragmentShader = expanded("lit.frag", templates.fragment, values, errors);
  return code;
}

// Why the scene's shaders would never call the student's function, or empty.
std::string unusedSeam(const Exercise& exercise, const Scene& scene) {
  const std::string_view name = exercise.seam().name;
  const bool phong = scene.lighting.model == LightingModel::Phong;
  const bool point =
      std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.type == LightType::Point; });
  const std::string what = exercise.id + "'s " + std::string(name);
  if (name == "specularTerm" && !phong) {
    return "lighting.model: " + what + " is Phong's term, which a Blinn-Phong scene never calls: export a Phong scene";
  }
  if (name == "blinnPhongTerm" && phong) {
    return "lighting.model: " + what +
           " is Blinn-Phong's term, which a Phong scene never calls: export a Blinn-Phong "
           "scene";
  }
  if ((name == "pointLightColor" || name == "attenuatedLight" || name == "attenuationFactor") && !point) {
    return "lights: " + what + " lights with a point light, and the scene has none: export a scene with one";
  }
  return {};
}

// Text as a JavaScript string literal in a script element.
std::string jsString(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '<') {
      out += "\\x3c";  // never "</script>"
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// `text` as `// ` comment lines of at most about 100 characters.
std::string commentLines(std::string_view text) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    end = end == std::string_view::npos ? text.size() : end;
    std::string line;
    for (std::size_t k = at; k < end;) {
      std::size_t word = text.find(' ', k);
      word = word == std::string_view::npos || word > end ? end : word;
      const std::string_view w = text.substr(k, word - k);
      if (!line.empty() && line.size() + 1 + w.size() > 97) {
        out += "// " + line + "\n";
        line.clear();
      }
      line += (line.empty() ? "" : " ") + std::string(w);
      k = word + 1;
    }
    out += "// " + line + "\n";
    at = end + 1;
  }
  // A script element's text ends at "</": the task never holds one, but keep it so.
  for (std::size_t k = out.find("</"); k != std::string::npos; k = out.find("</", k)) {
    out.insert(k + 1, " ");
  }
  return out;
}

// The bits of `mask` (top row first), and the RGB of each pixel it sets, in
// the order the page reads its pixels back: bottom row first (readPixels).
std::pair<std::string, std::string> referenceData(const StarterCase& c, int size) {
  const auto n = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
  std::string bits((n + 7) / 8, '\0');
  std::string rgb;
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t x = p % static_cast<std::size_t>(size);
    const std::size_t y = static_cast<std::size_t>(size) - 1 - p / static_cast<std::size_t>(size);
    const std::size_t top = y * static_cast<std::size_t>(size) + x;
    if (top >= c.mask.size() || c.mask[top] == 0 || 4 * top + 2 >= c.reference.size()) {
      continue;
    }
    bits[p / 8] = static_cast<char>(static_cast<unsigned char>(bits[p / 8]) | (1U << (p % 8)));
    rgb.append(reinterpret_cast<const char*>(&c.reference[4 * top]), 3);
  }
  return {encodeBase64(bits), encodeBase64(rgb)};
}

}  // namespace

WebglPage makeWebglPage(const WebglPageInput& input, const WebglPageTemplates& templates) {
  WebglPage page;
  const Scene& scene = input.scene;
  const StarterInput* starter = input.starter ? &*input.starter : nullptr;
  const ExerciseSeam* seam = starter != nullptr ? &starter->exercise.seam() : nullptr;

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
  if (starter != nullptr) {
    if (const std::string unused = unusedSeam(starter->exercise, scene); !unused.empty()) {
      page.errors.push_back(unused);
    }
  }
  const SceneCode code = sceneCode(scene, input.objectMeshes, input.meshes, templates, seam, page.errors);
  if (!page.ok()) {
    return page;
  }
  page.vertexShader = code.vertexShader;
  page.fragmentShader = code.fragmentShader;

  const bool phong = scene.lighting.model == LightingModel::Phong;
  const bool perVertex = scene.lighting.shading == ShadingMode::Vertex;
  const bool frame = scene.camera.frame && !input.sceneBounds.empty();
  const Camera& c = scene.camera;
  const float radius = std::max(0.5f * glm::length(input.sceneBounds.extent()), 1e-6f);
  std::string meshes;
  for (const ExportMesh& m : input.meshes) {
    meshes += meshData(m);
  }
  const LightingVariant variant = lightingVariantFor(scene.lighting, scene.lights);
  std::string lightCounts = variant.pointLights > 0 ? countOf(variant.pointLights, "point light") : "";
  if (variant.directionalLights > 0) {
    lightCounts += (lightCounts.empty() ? "" : ", ") + countOf(variant.directionalLights, "directional light");
  }
  const std::string summary = std::string(phong ? "Phong" : "Blinn-Phong") +
                              (perVertex ? ", lit per vertex" : ", lit per fragment") + "; " + lightCounts + "; " +
                              countOf(static_cast<int>(scene.objects.size()), "object") + ".";
  TemplateValues values;
  bool energy = code.energy;
  std::string check;
  std::string caseShaders;
  if (starter != nullptr) {
    // Each case's numbers and shaders (a pair of its own only where its lighting differs from the scene's).
    std::vector<std::pair<std::string, std::string>> pairs = {{page.vertexShader, page.fragmentShader}};
    std::vector<std::string> pairIds = {"'vertex-shader', 'fragment-shader'"};
    std::string cases;
    for (std::size_t k = 0; k < starter->cases.size(); ++k) {
      const StarterCase& sc = starter->cases[k];
      const SceneCode cc = sceneCode(sc.scene, sc.objectMeshes, input.meshes, templates, seam, page.errors);
      energy = energy || cc.energy;
      const std::pair<std::string, std::string> pair{cc.vertexShader, cc.fragmentShader};
      auto found = std::find(pairs.begin(), pairs.end(), pair);
      if (found == pairs.end()) {
        const std::string id = "case-" + std::to_string(k + 1);
        caseShaders += "<script id=\"" + id + "-vertex-shader\" type=\"x-shader/x-vertex\">\n" + cc.vertexShader +
                       "\n</script>\n<script id=\"" + id + "-fragment-shader\" type=\"x-shader/x-fragment\">\n" +
                       cc.fragmentShader + "\n</script>\n";
        pairs.push_back(pair);
        pairIds.push_back("'" + id + "-vertex-shader', '" + id + "-fragment-shader'");
        found = pairs.end() - 1;
      }
      const Camera& v = sc.scene.camera;
      const auto [mask, reference] = referenceData(sc, starter->size);
      cases += "  {  // case " + std::to_string(k + 1) + "\n    name: " + jsString(sc.name) +
               ",\n    hint: " + jsString(sc.hint) + ",\n    shaders: [" +
               pairIds[static_cast<std::size_t>(found - pairs.begin())] + "],\n    background: [" +
               vec3Text(sc.scene.background) + "],\n    camera: {eye: [" + vec3Text(v.eye) + "], target: [" +
               vec3Text(v.target) + "], up: [" + vec3Text(v.up) + "], fovy: " + number(v.fovyDeg) +
               ", near: " + number(v.nearPlane) + ", far: " + number(v.farPlane) + "},\n    lights: {\n" +
               cc.lightUniforms + "\n    },\n    objects: [\n" + cc.objects + "\n    ],\n" + "    mask: '" + mask +
               "',  // a bit a pixel, bottom row first: 1 where it is compared\n" + "    reference: '" + reference +
               "',  // R, G, B of each compared pixel\n  },\n";
    }
    if (!page.ok()) {
      page.vertexShader.clear();
      page.fragmentShader.clear();
      return page;
    }
    const Exercise& e = starter->exercise;
    values.text = {{"SIZE", std::to_string(starter->size)},
                   {"TOLERANCE", std::to_string(kImageTolerance)},
                   {"EXERCISE_INPUT", plainText(starter->exerciseInput)},
                   {"EXERCISE", "{id: " + jsString(e.id) + ", title: " + jsString(e.title) +
                                    ", maxLoopIterations: " + std::to_string(e.maxLoopIterations) + "}"},
                   {"CASES", cases.substr(0, cases.size() - 1)},
                   {"YOUR_FUNCTION_LINE", std::string(kYourFunctionLine)}};
    check = expanded("check.js", templates.check, values, page.errors);
    values.text["YOUR_FUNCTION"] =
        "// TODO: " + plainText(e.title) + " (" + plainText(starter->exerciseInput) + "): write this function.\n" +
        commentLines(e.task) +
        "// The page draws the scene with it. Save the page and reload it: the box at the bottom left\n"
        "// checks it on the exercise's " +
        std::to_string(e.cases.size()) + " test scenes against LightLab's own pictures of them.\n//\n" + e.stub;
    values.text["EXERCISE_TITLE"] = plainText(e.title);
    while (!values.text["YOUR_FUNCTION"].empty() && values.text["YOUR_FUNCTION"].back() == '\n') {
      values.text["YOUR_FUNCTION"].pop_back();
    }
  }
  values.flags = {
      {"ENERGY", energy}, {"FRAME", frame}, {"STARTER", starter != nullptr}, {"CASE_SHADERS", !caseShaders.empty()}};
  values.text.insert(
      {{"TITLE", plainText(input.title)},
       {"SUMMARY", summary},
       {"VERTEX_SHADER", page.vertexShader},
       {"FRAGMENT_SHADER", page.fragmentShader},
       {"CASE_SHADERS", caseShaders.empty() ? caseShaders : caseShaders.substr(0, caseShaders.size() - 1)},
       {"CHECK", check},
       {"BACKGROUND", vec3Text(scene.background)},
       {"EYE", vec3Text(c.eye)},
       {"TARGET", vec3Text(c.target)},
       {"UP", vec3Text(c.up)},
       {"FOVY", number(c.fovyDeg)},
       {"NEAR", number(c.nearPlane)},
       {"FAR", number(c.farPlane)},
       {"CENTRE", vec3Text(input.sceneBounds.centre())},
       {"RADIUS", number(radius)},
       {"LIGHT_UNIFORMS", code.lightUniforms},
       {"OBJECTS", code.objects},
       {"MESHES", meshes.substr(0, meshes.size() - 1)}});
  values.text["YOUR_FUNCTION_LINE"] = std::string(kYourFunctionLine);
  std::string html = expanded("page.html", templates.page, values, page.errors);
  if (page.ok()) {
    page.html = std::move(html) + "\n";
  } else {
    page.vertexShader.clear();
    page.fragmentShader.clear();
  }
  return page;
}

}  // namespace lightlab
