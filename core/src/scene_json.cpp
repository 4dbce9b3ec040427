// Scene files: reading with every error's key path, validation against the
// contract and the parameter table, and writing. Over 600 lines because
// the validator walks the whole contract (docs/scene-contract.md) key by
// key, and keeping reader and writer together keeps each key's spelling in
// one file.
#include "lightlab/scene_json.hpp"

#include "json_reader.hpp"
#include "number_text.hpp"

#include "lightlab/parameters.hpp"

#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <system_error>

namespace lightlab {

using nlohmann::json;

std::string SceneError::describe() const {
  std::string out = source;
  if (!keyPath.empty()) {
    out += ": " + keyPath;
  }
  out += ": " + message;
  return out;
}

std::string SceneParseResult::describe() const {
  std::string out;
  for (const SceneError& e : errors) {
    if (!out.empty()) {
      out += '\n';
    }
    out += e.describe();
  }
  return out;
}

namespace {

// Scene files are kilobytes; anything this large is not one, and reading it
// whole would only waste memory.
constexpr std::size_t kMaxSceneFileBytes = 64u << 20;

// JSON text of a value for a message. Strings from --set overrides are not
// checked for UTF-8 by the parser; dump() would throw on them, so invalid
// bytes are replaced instead.
std::string dumpValue(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

using json_reader::typeName;

std::string formatNumber(double v) {
  return number_text::shortest(v);
}

struct Range {
  double min;
  double max;
  bool minExclusive = false;
};
// The contract's structural limits: any finite number (positions,
// directions), or > 0 (near and far, which a perspective needs).
constexpr Range kAnyFinite{-HUGE_VAL, HUGE_VAL};
constexpr Range kPositive{0.0, HUGE_VAL, true};

// A parameter's limits come from its row of the table (lightlab/parameters.hpp),
// which the viewer's sliders read too.
constexpr Range inFile(const ParameterRange& p) {
  return Range{p.fileMin(), p.fileMax()};
}

// Walks one JSON document, filling a Scene and collecting every error with
// the key path where it occurred. Each reader returns false on error so its
// caller keeps the default and goes on: one run reports all problems.
class SceneReader : public json_reader::Reader<json> {
 public:
  using Reader::Reader;

  void readScene(const json& root, Scene& scene) {
    if (!expectObject(root, "", {"version", "background", "camera", "lighting", "lights", "objects"})) {
      return;
    }
    if (const json* v = find(root, "version")) {
      if (!v->is_number_integer() || v->get<long long>() != kSceneVersion) {
        error("version", "expected 1 (the only version of the contract), got " + dumpValue(*v));
      }
    }
    if (const json* v = find(root, "background")) {
      readVec3(*v, "background", scene.background, inFile(parameters::kBackground), true);
    }
    if (const json* v = find(root, "camera")) {
      readCamera(*v, "camera", scene.camera);
    }
    if (const json* v = find(root, "lighting")) {
      readLighting(*v, "lighting", scene.lighting);
    }
    if (const json* v = find(root, "lights")) {
      readLights(*v, "lights", scene.lights);
    }
    if (const json* v = find(root, "objects")) {
      readObjects(*v, "objects", scene.objects);
    }
  }

 private:
  using json_reader::Reader<json>::error;
  static std::string join(const std::string& path, std::string_view key) { return json_reader::join(path, key); }
  static std::string index(const std::string& path, std::size_t i) { return json_reader::index(path, i); }

  bool readNumber(const json& j, const std::string& path, float& out, Range range) {
    if (!j.is_number()) {
      error(path, std::string("expected a number, got ") + typeName(j));
      return false;
    }
    const double v = j.get<double>();
    if (!std::isfinite(v)) {
      error(path, "expected a finite number, got " + dumpValue(j));
      return false;
    }
    const bool belowMin = range.minExclusive ? !(v > range.min) : v < range.min;
    if (belowMin || v > range.max) {
      std::string expected =
          range.minExclusive ? "greater than " + formatNumber(range.min) : "at least " + formatNumber(range.min);
      if (std::isfinite(range.max)) {
        expected += " and at most " + formatNumber(range.max);
      }
      error(path, "expected a number " + expected + ", got " + formatNumber(v));
      return false;
    }
    // A finite double may still overflow the float the scene stores (1e39):
    // that would put an infinity into the scene, which files must not do.
    const auto f = static_cast<float>(v);
    if (!std::isfinite(f)) {
      error(path, "expected a number that fits a 32-bit float (magnitude below 3.4e38), got " + formatNumber(v));
      return false;
    }
    out = f;
    return true;
  }

  // An RGB triple or 3-vector; `greyAllowed` lets a single number stand for
  // all three components (the contract's "a single number means grey").
  bool readVec3(const json& j, const std::string& path, glm::vec3& out, Range range, bool greyAllowed) {
    if (greyAllowed && j.is_number()) {
      float g = 0.0f;
      if (!readNumber(j, path, g, range)) {
        return false;
      }
      out = glm::vec3(g);
      return true;
    }
    if (!j.is_array() || j.size() != 3) {
      error(path, std::string("expected an array of 3 numbers") + (greyAllowed ? " or one number" : "") + ", got " +
                      (j.is_array() ? "an array of " + std::to_string(j.size()) : typeName(j)));
      return false;
    }
    glm::vec3 v(0.0f);
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      ok = readNumber(j[static_cast<std::size_t>(i)], index(path, static_cast<std::size_t>(i)), v[i], range) && ok;
    }
    if (ok) {
      out = v;
    }
    return ok;
  }

  bool readNonZeroVec3(const json& j, const std::string& path, glm::vec3& out, const char* what) {
    glm::vec3 v = out;
    if (!readVec3(j, path, v, kAnyFinite, false)) {
      return false;
    }
    if (glm::dot(v, v) <= 0.0f) {
      error(path, std::string("expected a non-zero vector (") + what + "), got [0, 0, 0]");
      return false;
    }
    out = v;
    return true;
  }

  template <typename Enum>
  bool readEnum(const json& j, const std::string& path, Enum& out,
                std::initializer_list<std::pair<std::string_view, Enum>> choices) {
    std::string text;
    if (!readString(j, path, text)) {
      return false;
    }
    std::string list;
    for (const auto& [name, value] : choices) {
      if (text == name) {
        out = value;
        return true;
      }
      list += (list.empty() ? "\"" : ", \"") + std::string(name) + "\"";
    }
    error(path, "expected one of " + list + ", got \"" + text + "\"");
    return false;
  }

  void readCamera(const json& j, const std::string& path, Camera& cam) {
    if (!expectObject(j, path, {"eye", "target", "up", "fovy_deg", "near", "far", "frame"})) {
      return;
    }
    if (const json* v = find(j, "eye"))
      readVec3(*v, join(path, "eye"), cam.eye, kAnyFinite, false);
    if (const json* v = find(j, "target"))
      readVec3(*v, join(path, "target"), cam.target, kAnyFinite, false);
    if (const json* v = find(j, "up"))
      readNonZeroVec3(*v, join(path, "up"), cam.up, "the camera's up direction");
    if (const json* v = find(j, "fovy_deg")) {
      readNumber(*v, join(path, "fovy_deg"), cam.fovyDeg, inFile(parameters::kFovyDeg));
    }
    bool nearOk = true;
    if (const json* v = find(j, "near"))
      nearOk = readNumber(*v, join(path, "near"), cam.nearPlane, kPositive);
    bool farOk = true;
    if (const json* v = find(j, "far"))
      farOk = readNumber(*v, join(path, "far"), cam.farPlane, kPositive);
    if (nearOk && farOk && !(cam.farPlane > cam.nearPlane)) {
      error(join(path, "far"),
            "expected far greater than near (" + formatNumber(cam.nearPlane) + "), got " + formatNumber(cam.farPlane));
    }
    if (const json* v = find(j, "frame")) {
      if (!v->is_boolean()) {
        error(join(path, "frame"), std::string("expected true or false, got ") + typeName(*v));
      } else {
        cam.frame = v->get<bool>();
      }
    }
    const glm::vec3 forward = cam.target - cam.eye;
    if (glm::dot(forward, forward) <= 0.0f) {
      error(join(path, "target"), "expected a target different from the eye");
    } else if (glm::length(glm::cross(glm::normalize(forward), glm::normalize(cam.up))) < 1e-6f) {
      error(join(path, "up"), "expected an up direction not parallel to the view direction (target − eye)");
    }
  }

  void readLighting(const json& j, const std::string& path, LightingSettings& lighting) {
    if (!expectObject(j, path, {"model", "shading", "specular_normalisation"})) {
      return;
    }
    if (const json* v = find(j, "model")) {
      readEnum(*v, join(path, "model"), lighting.model,
               {{"phong", LightingModel::Phong}, {"blinn-phong", LightingModel::BlinnPhong}});
    }
    if (const json* v = find(j, "shading")) {
      readEnum(*v, join(path, "shading"), lighting.shading,
               {{"fragment", ShadingMode::Fragment}, {"vertex", ShadingMode::Vertex}});
    }
    if (const json* v = find(j, "specular_normalisation")) {
      readEnum(*v, join(path, "specular_normalisation"), lighting.normalisation,
               {{"none", SpecularNormalisation::None}, {"energy", SpecularNormalisation::Energy}});
    }
  }

  void readLights(const json& j, const std::string& path, std::vector<Light>& lights) {
    if (!j.is_array()) {
      error(path, std::string("expected an array of 1 to 8 lights, got ") + typeName(j));
      return;
    }
    if (j.empty() || j.size() > kMaxLights) {
      error(path, "expected 1 to 8 lights, got " + std::to_string(j.size()));
      return;
    }
    lights.assign(j.size(), Light{});
    for (std::size_t i = 0; i < j.size(); ++i) {
      readLight(j[i], index(path, i), lights[i]);
    }
  }

  void readLight(const json& j, const std::string& path, Light& light) {
    if (!expectObject(j, path, {"type", "position", "direction", "ambient", "diffuse", "specular", "attenuation"})) {
      return;
    }
    if (const json* v = find(j, "type")) {
      readEnum(*v, join(path, "type"), light.type,
               {{"point", LightType::Point}, {"directional", LightType::Directional}});
    }
    const bool point = light.type == LightType::Point;
    if (const json* v = find(j, "position")) {
      if (!point) {
        error(join(path, "position"), "a directional light has no position (expected \"direction\")");
      } else {
        readVec3(*v, join(path, "position"), light.position, kAnyFinite, false);
      }
    }
    if (const json* v = find(j, "direction")) {
      if (point) {
        error(join(path, "direction"),
              R"(a point light has no direction (expected "position", or "type": "directional"))");
      } else {
        readNonZeroVec3(*v, join(path, "direction"), light.direction, "towards the light");
      }
    }
    if (const json* v = find(j, "ambient"))
      readVec3(*v, join(path, "ambient"), light.ambient, inFile(parameters::kLightIntensity), true);
    if (const json* v = find(j, "diffuse"))
      readVec3(*v, join(path, "diffuse"), light.diffuse, inFile(parameters::kLightIntensity), true);
    if (const json* v = find(j, "specular"))
      readVec3(*v, join(path, "specular"), light.specular, inFile(parameters::kLightIntensity), true);
    if (const json* v = find(j, "attenuation")) {
      const std::string p = join(path, "attenuation");
      if (!point) {
        error(p, "only point lights are attenuated");
      } else {
        glm::vec3 k(1.0f, 0.0f, 0.0f);
        if (readVec3(*v, p, k, inFile(parameters::kAttenuation), false)) {
          if (k == glm::vec3(0.0f)) {
            error(p, "expected [a, b, c] not all zero (1/(a + b·d + c·d²) would be infinite)");
          } else {
            light.attenuation = k;
          }
        }
      }
    }
  }

  void readObjects(const json& j, const std::string& path, std::vector<SceneObject>& objects) {
    if (!j.is_array()) {
      error(path, std::string("expected an array of objects, got ") + typeName(j));
      return;
    }
    if (j.empty()) {
      error(path, "expected at least one object, got an empty array");
      return;
    }
    objects.assign(j.size(), SceneObject{});
    for (std::size_t i = 0; i < j.size(); ++i) {
      readObject(j[i], index(path, i), objects[i]);
    }
  }

  void readObject(const json& j, const std::string& path, SceneObject& object) {
    if (!expectObject(j, path, {"mesh", "transforms", "material"})) {
      return;
    }
    if (const json* v = find(j, "mesh")) {
      readMesh(*v, join(path, "mesh"), object.mesh);
    }
    if (const json* v = find(j, "transforms")) {
      readTransforms(*v, join(path, "transforms"), object.transforms);
    }
    if (const json* v = find(j, "material")) {
      readMaterial(*v, join(path, "material"), object.material);
    }
  }

  void readMesh(const json& j, const std::string& path, MeshSource& mesh) {
    if (j.is_object()) {
      if (!expectObject(j, path, {"gltf"})) {
        return;
      }
      const json* g = find(j, "gltf");
      if (!g) {
        error(path, R"(expected {"gltf": "path/to/model.gltf"})");
        return;
      }
      std::string file;
      if (readString(*g, join(path, "gltf"), file)) {
        if (file.empty()) {
          error(join(path, "gltf"), "expected a file path, got an empty string");
        } else {
          mesh = GltfMeshRef{file};
        }
      }
      return;
    }
    if (!j.is_string()) {
      error(path, std::string(R"(expected "cube", "sphere", "torus", "plane" or {"gltf": path}, got )") + typeName(j));
      return;
    }
    BuiltinMesh kind = BuiltinMesh::Cube;
    if (readEnum(j, path, kind,
                 {{"cube", BuiltinMesh::Cube},
                  {"sphere", BuiltinMesh::Sphere},
                  {"torus", BuiltinMesh::Torus},
                  {"plane", BuiltinMesh::Plane}})) {
      mesh = kind;
    }
  }

  void readTransforms(const json& j, const std::string& path, TransformStack& stack) {
    if (!j.is_array()) {
      error(path, std::string("expected an array of transforms, got ") + typeName(j));
      return;
    }
    stack.clear();
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string p = index(path, i);
      const json& op = j[i];
      if (!op.is_object() || op.size() != 1) {
        error(p, R"(expected an object with exactly one of "translate", "rotate", "scale")");
        continue;
      }
      // Not `const auto& [key, value] = *op.items().begin()`: nlohmann's
      // iteration_proxy_value::operator* returns a reference to the iterator
      // itself, a temporary that dies at the end of that line.
      const auto first = op.begin();
      const std::string& key = first.key();  // the key lives in `op`
      const json& value = first.value();
      const std::string vp = join(p, key);
      if (key == "translate") {
        Translate t;
        if (readVec3(value, vp, t.offset, kAnyFinite, false))
          stack.emplace_back(t);
      } else if (key == "rotate") {
        Rotate r;
        if (!expectObject(value, vp, {"angle_deg", "axis"}))
          continue;
        bool ok = true;
        if (const json* a = find(value, "angle_deg"))
          ok = readNumber(*a, join(vp, "angle_deg"), r.angleDeg, inFile(parameters::kAngleDeg)) && ok;
        else {
          error(vp, "expected \"angle_deg\"");
          ok = false;
        }
        if (const json* a = find(value, "axis"))
          ok = readNonZeroVec3(*a, join(vp, "axis"), r.axis, "the rotation axis") && ok;
        else {
          error(vp, "expected \"axis\"");
          ok = false;
        }
        if (ok)
          stack.emplace_back(r);
      } else if (key == "scale") {
        Scale s;
        if (!readVec3(value, vp, s.factors, kAnyFinite, true))
          continue;
        if (value.is_number() && s.factors.x == 0.0f) {
          // "scale": 0 has no components to name.
          error(vp, "expected a non-zero scale factor (a zero scale flattens the object and has no normal matrix)");
          continue;
        }
        bool ok = true;
        for (int c = 0; c < 3; ++c) {
          if (s.factors[c] == 0.0f) {
            error(index(vp, static_cast<std::size_t>(c)),
                  "expected a non-zero scale factor (a zero scale flattens the object and has no normal matrix)");
            ok = false;
          }
        }
        if (ok)
          stack.emplace_back(s);
      } else {
        error(vp, "unknown key (expected one of: translate, rotate, scale)");
      }
    }
  }

  void readMaterial(const json& j, const std::string& path, Material& m) {
    if (!expectObject(j, path, {"ka", "kd", "ks", "shininess"})) {
      return;
    }
    if (const json* v = find(j, "ka"))
      readVec3(*v, join(path, "ka"), m.ka, inFile(parameters::kReflectance), true);
    if (const json* v = find(j, "kd"))
      readVec3(*v, join(path, "kd"), m.kd, inFile(parameters::kReflectance), true);
    if (const json* v = find(j, "ks"))
      readVec3(*v, join(path, "ks"), m.ks, inFile(parameters::kReflectance), true);
    if (const json* v = find(j, "shininess")) {
      readNumber(*v, join(path, "shininess"), m.shininess, inFile(parameters::kShininess));
    }
  }
};

// Splits "objects[0].material.shininess" into keys and indices and writes
// `value` there, creating objects on the way. Indices must exist already
// (one past the end appends), so a typo cannot create a stray array entry.
std::optional<std::string> applyOverride(json& root, const SceneOverride& o) {
  json* node = &root;
  std::string_view rest = o.keyPath;
  std::string walked;
  if (rest.empty()) {
    return "empty key path";
  }
  while (!rest.empty()) {
    if (rest.front() == '[') {
      const std::size_t close = rest.find(']');
      std::size_t i = 0;
      const auto [ptr, ec] =
          std::from_chars(rest.data() + 1, rest.data() + (close == std::string_view::npos ? 1 : close), i);
      if (close == std::string_view::npos || ec != std::errc() || ptr != rest.data() + close) {
        return "expected [index] after '" + walked + "'";
      }
      if (!node->is_array()) {
        if (node->is_null()) {
          *node = json::array();
        } else {
          return "'" + walked + "' is not an array";
        }
      }
      if (i > node->size()) {
        return "index " + std::to_string(i) + " is past the end of '" + walked + "' (" + std::to_string(node->size()) +
               " entries)";
      }
      if (i == node->size()) {
        node->push_back(json::object());
      }
      walked += std::string(rest.substr(0, close + 1));
      node = &(*node)[i];
      rest.remove_prefix(close + 1);
      if (!rest.empty() && rest.front() == '.') {
        rest.remove_prefix(1);
      }
      continue;
    }
    const std::size_t end = rest.find_first_of(".[");
    const std::string key(rest.substr(0, end));
    if (key.empty()) {
      return "empty key after '" + walked + "'";
    }
    if (node->is_null()) {
      *node = json::object();
    }
    if (!node->is_object()) {
      return "'" + walked + "' is not an object";
    }
    walked += (walked.empty() ? "" : ".") + key;
    node = &(*node)[key];
    rest.remove_prefix(end == std::string_view::npos ? rest.size() : end);
    if (!rest.empty() && rest.front() == '.') {
      rest.remove_prefix(1);
    }
  }
  // A value that is not JSON (blinn-phong, sphere) is taken as a string.
  json value = json::parse(o.value, nullptr, false);
  *node = value.is_discarded() ? json(o.value) : std::move(value);
  return std::nullopt;
}

// nlohmann stops at a number too large for a double (1e999, which JSON can
// write) with an out_of_range error that says neither where nor in which
// key. A second, SAX pass over the text finds the key path of the value it
// stopped at, so the error names it like every other bad value.
class StopPointFinder final : public nlohmann::json_sax<json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    m_stack.push_back(Frame{false, 0, {}});
    return true;
  }
  bool key(string_t& k) override {
    m_stack.back().key = k;
    return true;
  }
  bool end_object() override {
    m_stack.pop_back();
    return value();
  }
  bool start_array(std::size_t) override {
    m_stack.push_back(Frame{true, 0, {}});
    return true;
  }
  bool end_array() override {
    m_stack.pop_back();
    return value();
  }
  bool parse_error(std::size_t, const std::string& lastToken, const json::exception& e) override {
    m_token = lastToken;
    m_id = e.id;
    return false;
  }

  /// The key path of the value being read when parsing stopped.
  std::string path() const {
    std::string out;
    for (const Frame& f : m_stack) {
      out += f.array ? "[" + std::to_string(f.next) + "]" : (out.empty() ? "" : ".") + f.key;
    }
    return out;
  }
  const std::string& token() const { return m_token; }
  int id() const { return m_id; }

 private:
  struct Frame {
    bool array;
    std::size_t next;  ///< index of the next element, arrays only
    std::string key;   ///< the latest key, objects only
  };
  bool value() {
    if (!m_stack.empty() && m_stack.back().array) {
      ++m_stack.back().next;
    }
    return true;
  }
  std::vector<Frame> m_stack;
  std::string m_token;
  int m_id = 0;
};

using json_reader::lineAndColumn;

// Shortest decimal that reads back as the same float: 0.2f is written "0.2",
// not "0.20000000298023224".
json number(float v) {
  return number_text::shortestAsDouble(v);
}
json vec3(const glm::vec3& v) {
  return json::array({number(v.x), number(v.y), number(v.z)});
}

}  // namespace

SceneParseResult parseScene(std::string_view text, std::string_view source,
                            const std::vector<SceneOverride>& overrides) {
  SceneParseResult result;
  const std::string src(source);
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    const auto [line, column] = lineAndColumn(text, e.byte == 0 ? 0 : e.byte - 1);
    std::string what = e.what();
    // nlohmann's message starts "[json.exception.parse_error.101] parse error at line 1, column 2: ";
    // keep only the part after the location, which we give in our own words.
    if (const std::size_t colon = what.find(": "); colon != std::string::npos) {
      what = what.substr(colon + 2);
    }
    result.errors.push_back(SceneError{
        src, "", "line " + std::to_string(line) + ", column " + std::to_string(column) + ": invalid JSON: " + what});
    return result;
  } catch (const json::out_of_range& e) {
    StopPointFinder finder;
    json::sax_parse(text.begin(), text.end(), &finder);
    result.errors.push_back(
        SceneError{src, finder.path(),
                   finder.id() == 406 ? "expected a finite number, got " + finder.token() : std::string(e.what())});
    return result;
  }
  for (const SceneOverride& o : overrides) {
    if (auto problem = applyOverride(root, o)) {
      result.errors.push_back(SceneError{src, o.keyPath, "cannot override: " + *problem});
    }
  }
  if (!result.errors.empty()) {
    return result;
  }
  Scene scene;
  SceneReader reader(src);
  reader.readScene(root, scene);
  result.errors = reader.takeErrors();
  if (result.errors.empty()) {
    result.scene = std::move(scene);
  }
  return result;
}

SceneParseResult loadSceneFile(const std::filesystem::path& path, const std::vector<SceneOverride>& overrides) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return SceneParseResult{std::nullopt, {SceneError{name, "", "no such file"}}};
  }
  if (std::filesystem::is_directory(path, ec)) {
    return SceneParseResult{std::nullopt, {SceneError{name, "", "is a folder, expected a scene file (.json)"}}};
  }
  // C stdio rather than iostreams: ferror() tells a failed read (an I/O
  // error, /proc/self/mem) from the end of the file, which a filebuf cannot.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(name.c_str(), "rb"), &std::fclose);
  if (!file) {
    const int err = errno;
    return SceneParseResult{std::nullopt, {SceneError{name, "", std::string("cannot be read: ") + std::strerror(err)}}};
  }
  std::string text;
  char chunk[65536];
  while (const std::size_t n = std::fread(chunk, 1, sizeof chunk, file.get())) {
    text.append(chunk, n);
    if (text.size() > kMaxSceneFileBytes) {
      return SceneParseResult{std::nullopt,
                              {SceneError{name, "",
                                          "is larger than " + std::to_string(kMaxSceneFileBytes >> 20) +
                                              " MiB; a scene file is a few kilobytes of JSON"}}};
    }
  }
  if (std::ferror(file.get())) {
    const int err = errno;
    return SceneParseResult{std::nullopt, {SceneError{name, "", std::string("read error: ") + std::strerror(err)}}};
  }
  return parseScene(text, name, overrides);
}

std::optional<SceneOverride> parseOverride(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    return std::nullopt;
  }
  return SceneOverride{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

std::string sceneToJson(const Scene& scene, JsonLayout layout) {
  json root;
  root["version"] = scene.version;
  root["background"] = vec3(scene.background);
  const Camera& c = scene.camera;
  root["camera"] = {
      {"eye", vec3(c.eye)},          {"target", vec3(c.target)},  {"up", vec3(c.up)}, {"fovy_deg", number(c.fovyDeg)},
      {"near", number(c.nearPlane)}, {"far", number(c.farPlane)}, {"frame", c.frame}};
  root["lighting"] = {
      {"model", scene.lighting.model == LightingModel::Phong ? "phong" : "blinn-phong"},
      {"shading", scene.lighting.shading == ShadingMode::Fragment ? "fragment" : "vertex"},
      {"specular_normalisation", scene.lighting.normalisation == SpecularNormalisation::None ? "none" : "energy"}};
  json lights = json::array();
  for (const Light& l : scene.lights) {
    json jl;
    if (l.type == LightType::Point) {
      jl["type"] = "point";
      jl["position"] = vec3(l.position);
      jl["attenuation"] = vec3(l.attenuation);
    } else {
      jl["type"] = "directional";
      jl["direction"] = vec3(l.direction);
    }
    jl["ambient"] = vec3(l.ambient);
    jl["diffuse"] = vec3(l.diffuse);
    jl["specular"] = vec3(l.specular);
    lights.push_back(std::move(jl));
  }
  root["lights"] = std::move(lights);
  json objects = json::array();
  for (const SceneObject& o : scene.objects) {
    json jo;
    if (const auto* builtin = std::get_if<BuiltinMesh>(&o.mesh)) {
      jo["mesh"] = builtinMeshName(*builtin);
    } else {
      jo["mesh"] = {{"gltf", std::get<GltfMeshRef>(o.mesh).path}};
    }
    json transforms = json::array();
    for (const TransformOp& op : o.transforms) {
      if (const auto* t = std::get_if<Translate>(&op)) {
        transforms.push_back({{"translate", vec3(t->offset)}});
      } else if (const auto* r = std::get_if<Rotate>(&op)) {
        transforms.push_back({{"rotate", {{"angle_deg", number(r->angleDeg)}, {"axis", vec3(r->axis)}}}});
      } else {
        transforms.push_back({{"scale", vec3(std::get<Scale>(op).factors)}});
      }
    }
    jo["transforms"] = std::move(transforms);
    jo["material"] = {{"ka", vec3(o.material.ka)},
                      {"kd", vec3(o.material.kd)},
                      {"ks", vec3(o.material.ks)},
                      {"shininess", number(o.material.shininess)}};
    objects.push_back(std::move(jo));
  }
  root["objects"] = std::move(objects);
  if (layout == JsonLayout::Compact) {
    return root.dump(-1, ' ', false, json::error_handler_t::replace);
  }
  return root.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace lightlab
