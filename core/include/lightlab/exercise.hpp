#pragma once

// A shader exercise: a task in words, the GLSL stub of one function of the
// shipped shaders, and hidden test cases (scenes) on which the student's
// function must give the shipped program's image. The file format is
// docs/exercise-format.md; it is read with the same rules and the same kind
// of errors as scene files and lessons (every problem, with its key path,
// e.g. cases[2].scene.lights[0].position).

#include "lightlab/scene.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/text_translations.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// The work budget a student's function gets unless its exercise sets
/// `max_loop_iterations`: far more than any built-in exercise's solution
/// needs (they need none), far less than would stall a page drawing
/// 256×256 pixels with it.
inline constexpr long long kDefaultMaxLoopIterations = 4096;

/// A function of the shipped shaders that an exercise may replace (a
/// "seam"): the student's definition takes the shipped one's place, by name,
/// in the assembled stage. The table is the one list of them
/// (exerciseSeams); the shaders keep these signatures.
struct ExerciseSeam {
  std::string_view name;       ///< "specularTerm"
  std::string_view signature;  ///< "float specularTerm(vec3 n, vec3 l, vec3 v, float alpha)"
  std::string_view file;       ///< the shaders/ file that defines it: "lighting.glsl"
  /// The feature define the student's programs are built with, empty if
  /// none: a hook that makes shadePoint call the function (pointLightColor,
  /// attenuatedLight) or use its result as is (worldNormal: the normal is
  /// not normalised again in per-vertex shading).
  std::string_view define;
  std::string_view contract;  ///< what the function must return, in words
};

/// Every seam, in the order the shaders define them.
const std::vector<ExerciseSeam>& exerciseSeams();

/// The seam named `name`, or nullptr.
const ExerciseSeam* findExerciseSeam(std::string_view name);

/// One hidden test: a scene on which the student's function must give the
/// reference's image.
struct ExerciseCase {
  std::string name;  ///< short, says what the case tries: "non-uniform scale after a rotation"
  /// Where the scene came from, as written: "builtin:ID", a scene file's
  /// path (relative to the exercise's folder), or empty for inline.
  std::string sceneRef;
  std::vector<SceneOverride> set;  ///< `--set`-style overrides applied to that scene
  /// The scene drawn: the source with the overrides (and `shading`) applied, validated.
  Scene scene;
  /// What a student can act on when this case fails: "the normal needs the
  /// inverse transpose of the model matrix".
  std::string hint;
  /// The name's and hint's own translations, when the file gives them as
  /// objects of languages (shown through shownText, text_translations.hpp).
  TextTranslations nameTranslations;
  TextTranslations hintTranslations;
  /// What the case is worth in a partial-credit score (`points`, 1 unless
  /// the file says otherwise): the grade is the sum over the passing cases.
  double points = 1.0;
  friend bool operator==(const ExerciseCase&, const ExerciseCase&) = default;
};

struct Exercise {
  std::string id;                      ///< "exercise-phong-specular"
  std::string title;                   ///< "The Phong specular term"
  std::string task;                    ///< the task in words (plain text, may have line breaks)
  TextTranslations titleTranslations;  ///< the title's own translations (text_translations.hpp)
  TextTranslations taskTranslations;   ///< the task's own translations
  std::string replaces;  ///< the seam's name: findExerciseSeam(replaces) is never nullptr for a parsed exercise
  std::string stub;      ///< the GLSL the student starts from: the function, its body to be written
  std::vector<ExerciseCase> cases;  ///< at least one
  /// The most loop iterations one call of the student's code may make,
  /// counted from its loops' constant bounds (nested loops multiply, a call
  /// inside a loop counts its callee's): `max_loop_iterations`, or
  /// kDefaultMaxLoopIterations (exercise_code.hpp).
  long long maxLoopIterations = kDefaultMaxLoopIterations;

  /// The most points the cases give: the sum of their `points`.
  double maxPoints() const;

  const ExerciseSeam& seam() const { return *findExerciseSeam(replaces); }
  friend bool operator==(const Exercise&, const Exercise&) = default;
};

struct ExerciseParseResult {
  std::optional<Exercise> exercise;  ///< set when there are no errors
  std::vector<SceneError> errors;    ///< every problem found, in file order
  bool ok() const { return exercise.has_value(); }
  /// All errors, one per line.
  std::string describe() const;
};

/// Parses and validates an exercise. `source` names it in messages; scene
/// files that cases name are read relative to `folder`. The stub is checked
/// as a student's code is (checkStudentCode): it must define the seam's
/// function with its signature.
ExerciseParseResult parseExercise(std::string_view json, std::string_view source, const std::filesystem::path& folder);

/// Reads an exercise file (its folder resolves the cases' scene files).
ExerciseParseResult loadExerciseFile(const std::filesystem::path& path);

/// "builtin:exercise-ID" (see builtin_exercises.hpp) or an exercise file's path.
ExerciseParseResult loadExercise(std::string_view input);

}  // namespace lightlab
