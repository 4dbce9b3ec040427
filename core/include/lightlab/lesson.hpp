#pragma once

// A lesson: the lecture as a sequence of steps, each a scene and the state
// of the teaching tools, stepped through with a presenter clicker. The file
// format is docs/lesson-format.md; it is read with the same rules and the
// same kind of errors as scene files (every problem, with its key path,
// e.g. steps[2].scene.lights[0].position).

#include "lightlab/challenge.hpp"
#include "lightlab/scene.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/transform.hpp"

#include <glm/vec3.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// The comparisons a step shows (the viewer's Teach ▸ Comparisons).
enum class LessonSplit { Off, Models, Shading };
/// Which part of the equation the image shows (term isolation).
enum class LessonTerms { All, Ambient, Diffuse, Specular, Attenuation };

/// The teaching tools as a step sets them: what the lecturer would
/// otherwise click before showing the step. A key a step leaves out takes
/// the value below, which is how a fresh viewer starts, so every step looks
/// the same whichever step came before it.
struct LessonTools {
  // The Teach windows open.
  bool explorer = false;
  bool probe = false;
  bool normals = false;
  bool compare = false;
  bool code = false;  ///< Show code: the shaders File ▸ Export as WebGL page… writes

  LessonSplit split = LessonSplit::Off;
  bool matched = true;      ///< the split's Blinn-Phong side uses the matched exponent e'(α)
  bool difference = false;  ///< heat map of |Phong − Blinn-Phong| (not with a split)
  float divider = 0.5f;     ///< the split's divider, a fraction of the view's width

  /// The probe's point: on object `object`, nearest to `point` (object space).
  struct ProbePoint {
    std::size_t object = 0;
    glm::vec3 point{0.0f};
    friend bool operator==(const ProbePoint&, const ProbePoint&) = default;
  };
  std::optional<ProbePoint> probePoint;
  int probeLight = 0;  ///< whose l, r and h the probe draws

  NormalTransformMode normalMatrix = NormalTransformMode::InverseTranspose;
  bool vertexNormals = false;
  bool faceNormals = false;

  LessonTerms terms = LessonTerms::All;
  int termLight = 0;  ///< whose attenuation the Attenuation term view shows

  friend bool operator==(const LessonTools&, const LessonTools&) = default;
};

/// One step of a lesson, of one of three kinds: "scene" (a scene and the
/// Teach tools), "challenge" (a scene and the parameters the student moves
/// to match a target rendered from their hidden values) or "exercise" (a
/// shader exercise, named only: the exercise's file says the rest).
struct LessonStep {
  std::string kind = "scene";
  std::string title;
  std::string notes;  ///< the lecturer's notes (plain text, may have line breaks)
  /// The title's and notes' own translations, when the file gives them as
  /// objects of languages (shown through shownText, text_translations.hpp).
  TextTranslations titleTranslations;
  TextTranslations notesTranslations;
  /// Where the scene came from, as written: "builtin:ID", a scene file's
  /// path (relative to the lesson's folder), or empty for a scene written
  /// inline in the step. Saving writes it back the same way.
  std::string sceneRef;
  std::vector<SceneOverride> set;  ///< `--set`-style overrides applied to that scene
  /// The scene the step shows: the source with the overrides applied, validated.
  Scene scene;
  LessonTools tools;
  /// Kind "challenge": the parameters, their hidden values and ranges.
  std::optional<Challenge> challenge;
  /// Kind "exercise": "builtin:exercise-ID" or an exercise file's path as
  /// written (relative to the lesson's folder).
  std::string exerciseRef;
  friend bool operator==(const LessonStep&, const LessonStep&) = default;
};

struct Lesson {
  std::string title;
  TextTranslations titleTranslations;  ///< the title's own translations
  std::vector<LessonStep> steps;       ///< at least one
  friend bool operator==(const Lesson&, const Lesson&) = default;
};

struct LessonParseResult {
  std::optional<Lesson> lesson;    ///< set when there are no errors
  std::vector<SceneError> errors;  ///< every problem found, in file order
  bool ok() const { return lesson.has_value(); }
  std::string describe() const;
};

/// True when `json` is a lesson rather than a scene: its top level is an
/// object with a "steps" array. (Anything else opens as a scene.)
bool looksLikeLesson(std::string_view json);

/// Parses and validates a lesson. `source` names it in messages; scene
/// files that steps name are read relative to `folder`.
LessonParseResult parseLesson(std::string_view json, std::string_view source, const std::filesystem::path& folder);

/// Reads a lesson file (its folder resolves the steps' scene files).
LessonParseResult loadLessonFile(const std::filesystem::path& path);

/// The lesson as JSON: a step with a scene reference (a built-in or a file)
/// is written as that reference and its overrides, any other inline.
/// parseLesson(lessonToJson(l)) == l while the referenced files are unchanged.
std::string lessonToJson(const Lesson& lesson, JsonLayout layout = JsonLayout::Indented);

/// A file name for step `index` (0-based) of `count`: "03-the-halfway-vector",
/// zero-padded to the digits `count` needs (at least two), the title in
/// lower-case ASCII words joined by '-' ("step" when nothing is left).
std::string stepSlug(std::size_t index, std::size_t count, std::string_view title);

}  // namespace lightlab
