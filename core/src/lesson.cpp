#include "lightlab/lesson.hpp"

#include "lightlab/builtin_scenes.hpp"

#include "json_reader.hpp"
#include "number_text.hpp"
#include "scene_source_reader.hpp"
#include "text_field_reader.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

namespace lightlab {

namespace {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr std::string_view kBuiltin = "builtin:";

template <typename E>
struct Named {
  const char* name;
  E value;
};
constexpr Named<LessonSplit> kSplits[] = {
    {"off", LessonSplit::Off}, {"models", LessonSplit::Models}, {"shading", LessonSplit::Shading}};
constexpr Named<NormalTransformMode> kNormalMatrices[] = {{"inverse-transpose", NormalTransformMode::InverseTranspose},
                                                          {"model", NormalTransformMode::ModelMatrix},
                                                          {"model-w1", NormalTransformMode::ModelMatrixW1}};
constexpr Named<LessonTerms> kTerms[] = {{"all", LessonTerms::All},
                                         {"ambient", LessonTerms::Ambient},
                                         {"diffuse", LessonTerms::Diffuse},
                                         {"specular", LessonTerms::Specular},
                                         {"attenuation", LessonTerms::Attenuation}};
constexpr const char* kWindows[] = {"explorer", "probe", "normals", "compare", "code"};

template <typename E, std::size_t N>
const char* nameOf(const Named<E> (&names)[N], E value) {
  for (const auto& n : names) {
    if (n.value == value) {
      return n.name;
    }
  }
  return names[0].name;
}

using json_reader::lineAndColumn;
using json_reader::typeName;

// Reads one lesson, collecting every error with its key path (the same
// manner as the scene reader: nothing is silently ignored).
class LessonReader : public json_reader::SceneSourceReader<json> {
 public:
  LessonReader(std::string source, fs::path folder) : SceneSourceReader(std::move(source), std::move(folder)) {}

  std::optional<Lesson> read(const json& root) {
    Lesson lesson;
    if (!expectObject(root, "", {"version", "title", "steps"})) {
      return std::nullopt;
    }
    if (const json* v = find(root, "version"); v && !(v->is_number_integer() && v->get<int>() == 1)) {
      error("version", "expected 1 (the only version of the lesson format)");
    }
    if (const json* v = find(root, "title")) {
      readText(*v, "title", lesson.title, lesson.titleTranslations);
    }
    const json* steps = find(root, "steps");
    if (!steps || !steps->is_array()) {
      error("steps", std::string("expected an array of steps, got ") + (steps ? typeName(*steps) : "nothing"));
    } else if (steps->empty()) {
      error("steps", "expected at least one step, got an empty array");
    } else {
      for (std::size_t i = 0; i < steps->size(); ++i) {
        LessonStep step;
        readStep((*steps)[i], "steps[" + std::to_string(i) + "]", step);
        lesson.steps.push_back(std::move(step));
      }
    }
    if (hasErrors()) {
      return std::nullopt;
    }
    return lesson;
  }

 private:
  static std::string join(const std::string& path, std::string_view key) { return json_reader::join(path, key); }

  // A text a student reads: a string or an object of languages.
  bool readText(const json& j, const std::string& path, std::string& out, TextTranslations& translations) {
    return json_reader::readText(j, path, out, translations,
                                 [this](const std::string& at, std::string message) { error(at, std::move(message)); });
  }

  void readIndex(const json& j, const std::string& path, int& out, int count, const char* what) {
    if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() >= count) {
      error(path, "expected " + std::string(what) + " from 0 to " + std::to_string(count - 1) + ", got " + j.dump());
      return;
    }
    out = j.get<int>();
  }

  template <typename E, std::size_t N>
  void readName(const json& j, const std::string& path, const Named<E> (&names)[N], E& out) {
    std::string list;
    for (const auto& n : names) {
      list += (list.empty() ? "\"" : ", \"") + std::string(n.name) + "\"";
      if (j.is_string() && j.get<std::string>() == n.name) {
        out = n.value;
        return;
      }
    }
    error(path,
          "expected one of " + list + ", got " + (j.is_string() ? "\"" + j.get<std::string>() + "\"" : typeName(j)));
  }

  void readStep(const json& j, const std::string& path, LessonStep& step) {
    if (!expectObject(j, path, {"kind", "title", "notes", "scene", "set", "tools", "challenge", "exercise"})) {
      return;
    }
    if (const json* v = find(j, "kind")) {
      readString(*v, join(path, "kind"), step.kind);
      if (step.kind != "scene" && step.kind != "challenge" && step.kind != "exercise") {
        error(join(path, "kind"), R"(expected one of "scene", "challenge", "exercise", got ")" + step.kind + "\"");
      }
    }
    if (const json* v = find(j, "title")) {
      readText(*v, join(path, "title"), step.title, step.titleTranslations);
    }
    if (step.title.empty()) {
      error(join(path, "title"), "expected the step's title (a string that is not empty)");
    }
    if (const json* v = find(j, "notes")) {
      readText(*v, join(path, "notes"), step.notes, step.notesTranslations);
    }
    if (const json* v = find(j, "set")) {
      readOverrides(*v, join(path, "set"), step.set);
    }
    const json* scene = find(j, "scene");
    const std::size_t errorsBefore = errorCount();
    if (!scene && step.kind == "exercise") {
      // An exercise brings its own scenes; the view shows the default one.
      readScene(json(std::string(kBuiltin) + "default"), join(path, "scene"), step.set, step.sceneRef, step.scene);
    } else if (!scene) {
      error(join(path, "scene"), R"(expected the step's scene: "builtin:ID", a scene file's path, or a scene object)");
    } else {
      readScene(*scene, join(path, "scene"), step.set, step.sceneRef, step.scene);
    }
    const bool sceneOk = errorCount() == errorsBefore;
    if (const json* v = find(j, "tools")) {
      readTools(*v, join(path, "tools"), step.scene, step.tools);
    }
    const json* challenge = find(j, "challenge");
    if (challenge && step.kind != "challenge") {
      error(join(path, "challenge"), R"(only in a step of "kind": "challenge")");
    } else if (!challenge && step.kind == "challenge") {
      error(join(path, "challenge"), "expected the challenge: an object with the parameters the student moves");
    } else if (challenge) {
      step.challenge.emplace();
      readChallenge(*challenge, join(path, "challenge"), sceneOk, step.scene, *step.challenge);
    }
    const json* exercise = find(j, "exercise");
    if (exercise && step.kind != "exercise") {
      error(join(path, "exercise"), R"(only in a step of "kind": "exercise")");
    } else if (!exercise && step.kind == "exercise") {
      error(join(path, "exercise"), R"(expected the exercise: "builtin:exercise-ID" or an exercise file's path)");
    } else if (exercise) {
      readString(*exercise, join(path, "exercise"), step.exerciseRef);
      if (exercise->is_string() && step.exerciseRef.empty()) {
        error(join(path, "exercise"), R"(expected "builtin:exercise-ID" or an exercise file's path, got "")");
      }
    }
  }

  // The parameters are checked against the step's scene (when it is valid):
  // each key path must name a number or a vector of 3 numbers there, its
  // hidden value must be of the same shape, in the slider's range and valid
  // by the scene's own rules, and must differ from the scene's value.
  void readChallenge(const json& j, const std::string& path, bool sceneOk, const Scene& scene, Challenge& c) {
    if (!expectObject(j, path, {"parameters", "target_set"})) {
      return;
    }
    const std::string listPath = join(path, "parameters");
    const json* list = find(j, "parameters");
    if (!list || !list->is_array() || list->empty()) {
      error(listPath,
            std::string("expected an array of 1 or more parameters, got ") + (!list              ? "nothing"
                                                                              : list->is_array() ? "an empty array"
                                                                                                 : typeName(*list)));
    } else {
      for (std::size_t i = 0; i < list->size(); ++i) {
        ChallengeParameter p;
        const std::string pp = listPath + "[" + std::to_string(i) + "]";
        if (readParameterEntry((*list)[i], pp, sceneOk, scene, p)) {
          for (const ChallengeParameter& other : c.parameters) {
            if (other.keyPath == p.keyPath) {
              error(join(pp, "path"), "\"" + p.keyPath + "\" is already a parameter of this challenge");
            }
          }
          c.parameters.push_back(std::move(p));
        }
      }
    }
    if (const json* v = find(j, "target_set")) {
      const std::size_t before = errorCount();
      readOverrides(*v, join(path, "target_set"), c.targetSet);
      if (sceneOk && errorCount() == before) {
        const SceneParseResult target = challengeTarget(scene, c);
        for (const SceneError& e : target.errors) {
          error(join(path, "target_set"), "the target is not a valid scene: " + e.keyPath + ": " + e.message);
        }
      }
    }
  }

  bool readParameterEntry(const json& j, const std::string& path, bool sceneOk, const Scene& scene,
                          ChallengeParameter& p) {
    if (!expectObject(j, path, {"path", "label", "hidden", "range", "log"})) {
      return false;
    }
    const std::size_t before = errorCount();
    const json* keyPath = find(j, "path");
    if (!keyPath || !keyPath->is_string() || keyPath->get<std::string>().empty()) {
      error(join(path, "path"), "expected the parameter's key path, as for --set (objects[0].material.shininess)");
      return false;
    }
    p.keyPath = keyPath->get<std::string>();
    p.label = p.keyPath;
    if (const json* v = find(j, "label")) {
      readText(*v, join(path, "label"), p.label, p.labelTranslations);
    }
    std::optional<ParameterValue> start;
    if (sceneOk) {
      std::string why;
      start = readParameter(scene, p.keyPath, &why);
      if (!start) {
        error(join(path, "path"), "\"" + p.keyPath + "\" " + why);
        return false;
      }
      p.components = start->components;
    }
    const std::optional<ParameterSlider> slider = defaultSlider(p.keyPath);
    if (slider) {
      p.min = slider->min;
      p.max = slider->max;
      p.logarithmic = slider->logarithmic;
    }
    bool haveRange = true;
    if (const json* v = find(j, "range")) {
      const bool ok = v->is_array() && v->size() == 2 && (*v)[0].is_number() && (*v)[1].is_number() &&
                      std::isfinite((*v)[0].get<double>()) && std::isfinite((*v)[1].get<double>()) &&
                      (*v)[0].get<double>() < (*v)[1].get<double>();
      if (!ok) {
        error(join(path, "range"), "expected [min, max]: two numbers, min < max (the slider's range)");
      } else {
        p.min = (*v)[0].get<float>();
        p.max = (*v)[1].get<float>();
      }
    } else if (!slider) {
      haveRange = false;
      error(join(path, "range"),
            "expected the slider's range [min, max] (there is no default range for \"" + p.keyPath + "\")");
    }
    if (const json* v = find(j, "log")) {
      readBool(*v, join(path, "log"), p.logarithmic);
      if (p.logarithmic && p.min < 0.0f) {
        error(join(path, "log"), "expected false: a logarithmic slider needs a range from 0 up");
      }
    }
    const json* hidden = find(j, "hidden");
    const std::string hp = join(path, "hidden");
    const bool vector = hidden && hidden->is_array();
    bool shapeOk = hidden && (hidden->is_number() || (vector && hidden->size() == 3));
    for (std::size_t i = 0; shapeOk && vector && i < 3; ++i) {
      shapeOk = (*hidden)[i].is_number();
    }
    if (!shapeOk || (start && (start->components == 3) != vector)) {
      error(hp, std::string("expected the hidden value (the target's): ") +
                    (start ? (start->components == 3 ? "3 numbers, as " + p.keyPath + " is a vector"
                                                     : "a number, as " + p.keyPath + " is a number")
                           : "a number or 3 numbers") +
                    ", got " + (hidden ? hidden->dump() : "nothing"));
      return false;
    }
    p.components = vector ? 3 : 1;
    for (int i = 0; i < p.components; ++i) {
      const double value = vector ? (*hidden)[static_cast<std::size_t>(i)].get<double>() : hidden->get<double>();
      p.hidden[i] = static_cast<float>(value);
      if (haveRange && !(value >= p.min && value <= p.max)) {
        error(vector ? hp + "[" + std::to_string(i) + "]" : hp,
              "expected a value in the slider's range [" + number_text::shortest(number_text::shortestAsDouble(p.min)) +
                  ", " + number_text::shortest(number_text::shortestAsDouble(p.max)) + "], got " +
                  (vector ? (*hidden)[static_cast<std::size_t>(i)].dump() : hidden->dump()));
      }
    }
    if (start && errorCount() == before) {
      // The scene's own rules (attenuation not all zero, α ≤ 10000...).
      const SceneParseResult target = parseScene(sceneToJson(scene, JsonLayout::Compact), source(),
                                                 {parameterOverride(p.keyPath, p.components, p.hidden)});
      for (const SceneError& e : target.errors) {
        error(hp, "not a valid value for " + p.keyPath + ": " + e.message);
      }
      if (target.ok() && start->value == p.hidden) {
        error(hp, "expected a value that differs from the scene's own (the target would be matched from the start)");
      }
    }
    return errorCount() == before;
  }

  void readTools(const json& j, const std::string& path, const Scene& scene, LessonTools& t) {
    if (!expectObject(j, path,
                      {"open", "split", "matched", "difference", "divider", "probe", "probe_light", "normal_matrix",
                       "vertex_normals", "face_normals", "terms", "term_light"})) {
      return;
    }
    const int lights = std::max<int>(1, static_cast<int>(scene.lights.size()));
    const int objects = std::max<int>(1, static_cast<int>(scene.objects.size()));
    if (const json* v = find(j, "open")) {
      readWindows(*v, join(path, "open"), t);
    }
    if (const json* v = find(j, "split")) {
      readName(*v, join(path, "split"), kSplits, t.split);
    }
    if (const json* v = find(j, "matched")) {
      readBool(*v, join(path, "matched"), t.matched);
    }
    if (const json* v = find(j, "difference")) {
      readBool(*v, join(path, "difference"), t.difference);
      if (t.difference && t.split != LessonSplit::Off) {
        error(join(path, "difference"), "expected false with a split (the difference view is the whole view)");
      }
    }
    if (const json* v = find(j, "divider")) {
      if (!v->is_number() || !(v->get<double>() >= 0.0 && v->get<double>() <= 1.0)) {
        error(join(path, "divider"), "expected a number from 0 to 1 (a fraction of the view's width)");
      } else {
        t.divider = v->get<float>();
      }
    }
    if (const json* v = find(j, "probe")) {
      readProbe(*v, join(path, "probe"), objects, t);
    }
    if (const json* v = find(j, "probe_light")) {
      readIndex(*v, join(path, "probe_light"), t.probeLight, lights, "a light index");
    }
    if (const json* v = find(j, "normal_matrix")) {
      readName(*v, join(path, "normal_matrix"), kNormalMatrices, t.normalMatrix);
    }
    if (const json* v = find(j, "vertex_normals")) {
      readBool(*v, join(path, "vertex_normals"), t.vertexNormals);
    }
    if (const json* v = find(j, "face_normals")) {
      readBool(*v, join(path, "face_normals"), t.faceNormals);
    }
    if (const json* v = find(j, "terms")) {
      readName(*v, join(path, "terms"), kTerms, t.terms);
    }
    if (const json* v = find(j, "term_light")) {
      readIndex(*v, join(path, "term_light"), t.termLight, lights, "a light index");
    }
  }

  void readWindows(const json& j, const std::string& path, LessonTools& t) {
    if (!j.is_array()) {
      error(path,
            std::string(R"(expected an array of windows ("explorer", "probe", "normals", "compare", "code"), got )") +
                typeName(j));
      return;
    }
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string name = j[i].is_string() ? j[i].get<std::string>() : std::string();
      bool* open = name == "explorer"  ? &t.explorer
                   : name == "probe"   ? &t.probe
                   : name == "normals" ? &t.normals
                   : name == "compare" ? &t.compare
                   : name == "code"    ? &t.code
                                       : nullptr;
      if (!open) {
        error(path + "[" + std::to_string(i) + "]",
              R"(expected one of "explorer", "probe", "normals", "compare", "code", got )" +
                  (j[i].is_string() ? "\"" + name + "\"" : std::string(typeName(j[i]))));
        continue;
      }
      *open = true;
    }
  }

  void readProbe(const json& j, const std::string& path, int objects, LessonTools& t) {
    if (!expectObject(j, path, {"object", "point"})) {
      return;
    }
    LessonTools::ProbePoint p;
    int object = 0;
    if (const json* v = find(j, "object")) {
      readIndex(*v, join(path, "object"), object, objects, "an object index");
    }
    p.object = static_cast<std::size_t>(object);
    const json* point = find(j, "point");
    bool ok = point && point->is_array() && point->size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) {
      ok = (*point)[i].is_number() && std::isfinite((*point)[i].get<double>());
      if (ok) {
        p.point[static_cast<int>(i)] = (*point)[i].get<float>();
      }
    }
    if (!ok) {
      error(join(path, "point"), "expected 3 numbers: the point on the object, in its own (object) space");
      return;
    }
    t.probePoint = p;
  }
};

json toolsToJson(const LessonTools& t) {
  const LessonTools fresh;
  json j = json::object();
  json open = json::array();
  const bool windows[] = {t.explorer, t.probe, t.normals, t.compare, t.code};
  for (std::size_t i = 0; i < std::size(kWindows); ++i) {
    if (windows[i]) {
      open.push_back(kWindows[i]);
    }
  }
  if (!open.empty()) {
    j["open"] = open;
  }
  // Only what differs from a fresh viewer: a step's file says what it sets.
  if (t.split != fresh.split) {
    j["split"] = nameOf(kSplits, t.split);
  }
  if (t.matched != fresh.matched) {
    j["matched"] = t.matched;
  }
  if (t.difference != fresh.difference) {
    j["difference"] = t.difference;
  }
  if (t.divider != fresh.divider) {
    j["divider"] = number_text::shortestAsDouble(t.divider);
  }
  if (t.probePoint) {
    j["probe"] = {
        {"object", t.probePoint->object},
        {"point",
         {number_text::shortestAsDouble(t.probePoint->point.x), number_text::shortestAsDouble(t.probePoint->point.y),
          number_text::shortestAsDouble(t.probePoint->point.z)}}};
  }
  if (t.probeLight != fresh.probeLight) {
    j["probe_light"] = t.probeLight;
  }
  if (t.normalMatrix != fresh.normalMatrix) {
    j["normal_matrix"] = nameOf(kNormalMatrices, t.normalMatrix);
  }
  if (t.vertexNormals != fresh.vertexNormals) {
    j["vertex_normals"] = t.vertexNormals;
  }
  if (t.faceNormals != fresh.faceNormals) {
    j["face_normals"] = t.faceNormals;
  }
  if (t.terms != fresh.terms) {
    j["terms"] = nameOf(kTerms, t.terms);
  }
  if (t.termLight != fresh.termLight) {
    j["term_light"] = t.termLight;
  }
  return j;
}

json challengeToJson(const Challenge& c) {
  json parameters = json::array();
  for (const ChallengeParameter& p : c.parameters) {
    json jp = json::object();
    jp["path"] = p.keyPath;
    if (p.label != p.keyPath || !p.labelTranslations.empty()) {
      jp["label"] = json_reader::textToJson<json>(p.label, p.labelTranslations);
    }
    if (p.components == 3) {
      jp["hidden"] = {number_text::shortestAsDouble(p.hidden.x), number_text::shortestAsDouble(p.hidden.y),
                      number_text::shortestAsDouble(p.hidden.z)};
    } else {
      jp["hidden"] = number_text::shortestAsDouble(p.hidden.x);
    }
    // Always written: a default range read back is the same range.
    jp["range"] = {number_text::shortestAsDouble(p.min), number_text::shortestAsDouble(p.max)};
    jp["log"] = p.logarithmic;
    parameters.push_back(jp);
  }
  json j = {{"parameters", parameters}};
  if (!c.targetSet.empty()) {
    json set = json::array();
    for (const SceneOverride& o : c.targetSet) {
      set.push_back(o.keyPath + "=" + o.value);
    }
    j["target_set"] = set;
  }
  return j;
}

}  // namespace

std::string LessonParseResult::describe() const {
  std::string text;
  for (const SceneError& e : errors) {
    text += (text.empty() ? "" : "\n") + e.describe();
  }
  return text;
}

bool looksLikeLesson(std::string_view text) {
  const json root = json::parse(text.begin(), text.end(), nullptr, false);
  return root.is_object() && root.contains("steps") && root["steps"].is_array();
}

LessonParseResult parseLesson(std::string_view text, std::string_view source, const fs::path& folder) {
  LessonParseResult result;
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    const auto [line, column] = lineAndColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    result.errors.push_back(
        SceneError{std::string(source), "",
                   "not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(column)});
    return result;
  }
  LessonReader reader{std::string(source), folder};
  result.lesson = reader.read(root);
  result.errors = reader.takeErrors();
  return result;
}

LessonParseResult loadLessonFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    LessonParseResult result;
    result.errors.push_back(SceneError{path.string(), "", "cannot read the file"});
    return result;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parseLesson(text, path.string(), path.parent_path());
}

std::string lessonToJson(const Lesson& lesson, JsonLayout layout) {
  json root = json::object();
  root["version"] = 1;
  root["title"] = json_reader::textToJson<json>(lesson.title, lesson.titleTranslations);
  json steps = json::array();
  for (const LessonStep& s : lesson.steps) {
    json step = json::object();
    if (s.kind != "scene") {
      step["kind"] = s.kind;
    }
    step["title"] = json_reader::textToJson<json>(s.title, s.titleTranslations);
    if (!s.notes.empty() || !s.notesTranslations.empty()) {
      step["notes"] = json_reader::textToJson<json>(s.notes, s.notesTranslations);
    }
    // An inline scene is written with its overrides applied; they are
    // written too (applied again they change nothing), so the step reads
    // back as it was.
    step["scene"] = s.sceneRef.empty() ? json::parse(sceneToJson(s.scene)) : json(s.sceneRef);
    if (!s.set.empty()) {
      json set = json::array();
      for (const SceneOverride& o : s.set) {
        set.push_back(o.keyPath + "=" + o.value);
      }
      step["set"] = set;
    }
    if (json tools = toolsToJson(s.tools); !tools.empty()) {
      step["tools"] = tools;
    }
    if (s.challenge) {
      step["challenge"] = challengeToJson(*s.challenge);
    }
    if (!s.exerciseRef.empty()) {
      step["exercise"] = s.exerciseRef;
    }
    steps.push_back(step);
  }
  root["steps"] = steps;
  return layout == JsonLayout::Compact ? root.dump() : root.dump(2) + "\n";
}

std::string stepSlug(std::size_t index, std::size_t count, std::string_view title) {
  const std::size_t digits = std::max<std::size_t>(2, std::to_string(std::max<std::size_t>(count, 1)).size());
  std::string number = std::to_string(index + 1);
  number.insert(0, digits > number.size() ? digits - number.size() : 0, '0');
  std::string words;
  bool gap = false;
  for (const char c : title) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x80 && std::isalnum(u)) {
      if (gap && !words.empty()) {
        words += '-';
      }
      words += static_cast<char>(std::tolower(u));
      gap = false;
    } else {
      gap = true;  // spaces, punctuation and non-ASCII letters (α) part words
    }
  }
  if (words.size() > 60) {
    words.resize(60);
    while (!words.empty() && words.back() == '-') {
      words.pop_back();
    }
  }
  return number + "-" + (words.empty() ? "step" : words);
}

}  // namespace lightlab
