#include "lightlab/exercise.hpp"

#include "lightlab/builtin_exercises.hpp"
#include "lightlab/builtin_scenes.hpp"
#include "lightlab/exercise_code.hpp"

#include "json_reader.hpp"
#include "scene_source_reader.hpp"
#include "text_field_reader.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <utility>

namespace lightlab {

namespace {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr std::string_view kBuiltin = "builtin:";

using json_reader::join;
using json_reader::typeName;

// A budget above this is a mistake in the file: ten million iterations per
// pixel would take hours on a software renderer.
constexpr long long kMaxLoopIterationsLimit = 1000000;

std::string seamNames() {
  std::string names;
  for (const ExerciseSeam& s : exerciseSeams()) {
    names += (names.empty() ? "\"" : ", \"") + std::string(s.name) + "\"";
  }
  return names;
}

// Reads one exercise, collecting every error with its key path, as the
// scene and lesson readers do.
class ExerciseReader : public json_reader::SceneSourceReader<json> {
 public:
  ExerciseReader(std::string source, fs::path folder) : SceneSourceReader(std::move(source), std::move(folder)) {}

  std::optional<Exercise> read(const json& root) {
    Exercise ex;
    if (!expectObject(root, "",
                      {"version", "id", "title", "task", "replaces", "stub", "max_loop_iterations", "cases"})) {
      return std::nullopt;
    }
    if (const json* v = find(root, "version"); v && !(v->is_number_integer() && v->get<int>() == 1)) {
      error("version", "expected 1 (the only version of the exercise format)");
    }
    readRequiredString(root, "id", "the exercise's id, e.g. \"exercise-phong-specular\"", ex.id);
    readRequiredText(root, "title", "the exercise's title", ex.title, ex.titleTranslations);
    readRequiredText(root, "task", "the task in words, for the student", ex.task, ex.taskTranslations);
    const ExerciseSeam* seam = nullptr;
    if (readRequiredString(root, "replaces", "the name of the shipped function the student writes", ex.replaces)) {
      seam = findExerciseSeam(ex.replaces);
      if (!seam) {
        error("replaces", "\"" + ex.replaces + "\" is not a function an exercise can replace (expected one of " +
                              seamNames() + ")");
      }
    }
    if (const json* v = find(root, "max_loop_iterations")) {
      if (!v->is_number_integer() || v->get<long long>() < 1 || v->get<long long>() > kMaxLoopIterationsLimit) {
        error("max_loop_iterations", "expected a whole number from 1 to " + std::to_string(kMaxLoopIterationsLimit) +
                                         " (the most loop iterations one call of the student's code may make), got " +
                                         (v->is_number() ? v->dump() : typeName(*v)));
      } else {
        ex.maxLoopIterations = v->get<long long>();
      }
    }
    if (readRequiredString(root, "stub", "the GLSL the student starts from", ex.stub) && seam) {
      for (const StudentCodeProblem& p : checkStudentCode(ex.stub, *seam, StudentCodeLimits{ex.maxLoopIterations})) {
        error("stub", (p.line > 0 ? "line " + std::to_string(p.line) + ": " : std::string()) + p.message);
      }
    }
    const json* cases = find(root, "cases");
    if (!cases || !cases->is_array()) {
      error("cases", std::string("expected an array of test cases, got ") + (cases ? typeName(*cases) : "nothing"));
    } else if (cases->empty()) {
      error("cases", "expected at least one test case, got an empty array");
    } else {
      for (std::size_t i = 0; i < cases->size(); ++i) {
        ExerciseCase c;
        readCase((*cases)[i], "cases[" + std::to_string(i) + "]", c);
        ex.cases.push_back(std::move(c));
      }
    }
    if (hasErrors()) {
      return std::nullopt;
    }
    return ex;
  }

 private:
  // A string that must be there and not be empty.
  bool readRequiredString(const json& obj, const char* key, const char* what, std::string& out,
                          const std::string& path = {}) {
    const json* v = find(obj, key);
    if (!v || !v->is_string() || v->get<std::string>().empty()) {
      error(join(path, key), "expected " + std::string(what) + " (a string that is not empty), got " +
                                 (v ? (v->is_string() ? std::string("an empty string") : typeName(*v)) : "nothing"));
      return false;
    }
    out = v->get<std::string>();
    return true;
  }

  // A text a student reads, which must be there and not be empty: a string,
  // or an object of languages whose "en" is not empty.
  bool readRequiredText(const json& obj, const char* key, const char* what, std::string& out,
                        TextTranslations& translations, const std::string& path = {}) {
    const json* v = find(obj, key);
    if (v && v->is_object()) {
      const auto report = [this](const std::string& at, std::string message) { error(at, std::move(message)); };
      if (!json_reader::readText(*v, join(path, key), out, translations, report)) {
        return false;
      }
      if (out.empty()) {
        error(join(join(path, key), "en"),
              "expected " + std::string(what) + " (\"en\": a string that is not empty), got an empty string");
        return false;
      }
      return true;
    }
    translations.clear();
    return readRequiredString(obj, key, what, out, path);
  }

  void readCase(const json& j, const std::string& path, ExerciseCase& c) {
    if (!expectObject(j, path, {"name", "scene", "set", "shading", "hint", "points"})) {
      return;
    }
    if (const json* v = find(j, "points")) {
      if (!v->is_number() || !(v->get<double>() >= 0.0) || v->get<double>() > 1000.0) {
        error(join(path, "points"), "expected what the case is worth, a number from 0 to 1000, got " +
                                        (v->is_number() ? v->dump() : typeName(*v)));
      } else {
        c.points = v->get<double>();
      }
    }
    readRequiredText(j, "name", "the case's name, e.g. \"non-uniform scale after a rotation\"", c.name,
                     c.nameTranslations, path);
    readRequiredText(j, "hint", "what a student can act on when the case fails", c.hint, c.hintTranslations, path);
    if (const json* v = find(j, "set")) {
      readOverrides(*v, join(path, "set"), c.set);
    }
    if (const json* v = find(j, "shading")) {
      if (!v->is_string() || (v->get<std::string>() != "vertex" && v->get<std::string>() != "fragment")) {
        error(join(path, "shading"), std::string(R"(expected "vertex" or "fragment", got )") +
                                         (v->is_string() ? "\"" + v->get<std::string>() + "\"" : typeName(*v)));
      } else {
        // The same as --set lighting.shading=...: checked by the scene's rules.
        c.set.push_back(SceneOverride{"lighting.shading", "\"" + v->get<std::string>() + "\""});
      }
    }
    const json* scene = find(j, "scene");
    if (!scene) {
      error(join(path, "scene"), R"(expected the case's scene: "builtin:ID", a scene file's path, or a scene object)");
    } else {
      readScene(*scene, join(path, "scene"), c.set, c.sceneRef, c.scene);
    }
  }
};

}  // namespace

const std::vector<ExerciseSeam>& exerciseSeams() {
  static const std::vector<ExerciseSeam> seams = {
      {"pointLightColor",
       "vec3 pointLightColor(vec3 p, vec3 n, vec3 lightPosition, vec3 lightColor, vec3 ambientLight, vec3 kd, vec3 ka)",
       "lighting.glsl", "LIGHTLAB_EXERCISE_POINT_LIGHT",
       "the ambient + diffuse colour a point light gives the surface point p with unit normal n: "
       "ka * ambientLight + kd * lightColor * max(n.l, 0), l the unit vector from p to lightPosition"},
      {"specularTerm", "float specularTerm(vec3 n, vec3 l, vec3 v, float alpha)", "lighting.glsl", "",
       "Phong's max(r.v, 0)^alpha for unit n (normal), l (to the light) and v (to the eye), r = reflect(-l, n); "
       "0 where n.l <= 0"},
      {"blinnPhongTerm", "float blinnPhongTerm(vec3 n, vec3 l, vec3 v, float alpha)", "lighting.glsl", "",
       "Blinn-Phong's max(n.h, 0)^alpha with h = normalize(l + v); 0 where n.l <= 0"},
      {"attenuationFactor", "float attenuationFactor(vec3 abc, float d)", "lighting.glsl", "",
       "1 / (a + b d + c d^2) for abc = (a, b, c) at distance d"},
      {"attenuatedLight", "vec3 attenuatedLight(vec3 ambient, vec3 diffuse, vec3 specular, vec3 abc, float d)",
       "lighting.glsl", "LIGHTLAB_EXERCISE_ATTENUATION",
       "a point light's share at distance d from its terms as computed without attenuation, with "
       "1 / (a + b d + c d^2) applied where the equation applies it"},
      {"worldNormal", "vec3 worldNormal(mat4 modelMatrix, vec3 normal)", "phong.vert", "LIGHTLAB_EXERCISE_NORMAL_AS_IS",
       "the unit world-space normal of the object-space normal `normal` of an object drawn with modelMatrix"},
  };
  return seams;
}

const ExerciseSeam* findExerciseSeam(std::string_view name) {
  for (const ExerciseSeam& s : exerciseSeams()) {
    if (s.name == name) {
      return &s;
    }
  }
  return nullptr;
}

double Exercise::maxPoints() const {
  double sum = 0.0;
  for (const ExerciseCase& c : cases) {
    sum += c.points;
  }
  return sum;
}

std::string ExerciseParseResult::describe() const {
  std::string text;
  for (const SceneError& e : errors) {
    text += (text.empty() ? "" : "\n") + e.describe();
  }
  return text;
}

ExerciseParseResult parseExercise(std::string_view text, std::string_view source, const fs::path& folder) {
  ExerciseParseResult result;
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    const auto [line, column] = json_reader::lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    result.errors.push_back(
        SceneError{std::string(source), "",
                   "not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(column)});
    return result;
  }
  ExerciseReader reader{std::string(source), folder};
  result.exercise = reader.read(root);
  result.errors = reader.takeErrors();
  return result;
}

ExerciseParseResult loadExerciseFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ExerciseParseResult r;
    r.errors.push_back(SceneError{path.string(), "", "cannot read the file (missing, or not readable)"});
    return r;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseExercise(text.str(), path.string(), path.parent_path());
}

ExerciseParseResult loadExercise(std::string_view input) {
  if (input.starts_with(kBuiltin)) {
    const std::string_view id = input.substr(kBuiltin.size());
    ExerciseParseResult r;
    r.exercise = findBuiltinExercise(id);
    if (!r.exercise) {
      std::string ids;
      for (const BuiltinExercise& b : builtinExercises()) {
        ids += (ids.empty() ? "" : ", ") + std::string(b.id);
      }
      r.errors.push_back(SceneError{std::string(input), "",
                                    "no built-in exercise \"" + std::string(id) + "\" (expected one of: " + ids + ")"});
    }
    return r;
  }
  return loadExerciseFile(fs::path(input));
}

}  // namespace lightlab
