#pragma once

// The grading engine: a student's function against the shipped shaders,
// one test case at a time, in the GL context that is current. Each case is
// drawn three times at one size (the objects' coverage, the reference, the
// student's) and compared over each object's interior. The headless grader
// (headless/exercise_grader) runs every case in its child process; the web
// page runs a few per frame in its own context, so the page keeps drawing.
// Both give the same report, which is what makes their verdicts agree.

#include "image/png_file.hpp"
#include "render/mesh_library.hpp"
#include "render/scene_renderer.hpp"
#include "render/shader_source.hpp"

#include "lightlab/exercise.hpp"
#include "lightlab/grade_report.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

inline constexpr int kGradeImageSize = 256;  ///< each case is rendered at this size, square
/// Pixels this close to a silhouette (an object's edge against the
/// background or another object) are not compared: coverage there differs
/// by rasterisation, not by the equation.
inline constexpr int kGradeSilhouetteMargin = 2;

/// The pictures of a failing case, for platforms that show them.
struct FailingCaseImages {
  std::size_t caseIndex = 0;
  RgbaImage yours;
  RgbaImage reference;
  RgbaImage difference;  ///< |yours - reference| × 8 per channel, opaque
};

class ExerciseCaseGrader {
 public:
  struct Options {
    std::string studentFileName = "student.glsl";  ///< how messages name the student's code
    int size = kGradeImageSize;
    bool keepFailingImages = false;  ///< keep the pictures of the first failing case
  };

  /// Checks the code (checkStudentCode with the exercise's budget: refused
  /// code is never compiled) and builds the reference's and the student's
  /// programs in the current context. When either fails, done() is true at
  /// once and report() says why (Refused, CompileError or Error).
  ///
  /// `reference`, when given, is a renderer of the shipped shaders to draw
  /// the reference with instead of building one (the web page keeps one for
  /// every grading, so each check compiles only the student's programs); it
  /// must outlive the grader and be of `shipped`.
  ExerciseCaseGrader(const Exercise& exercise, std::string_view studentCode, const ShaderFileSource& shipped,
                     Options options, SceneRenderer* reference = nullptr);
  ~ExerciseCaseGrader();
  ExerciseCaseGrader(const ExerciseCaseGrader&) = delete;
  ExerciseCaseGrader& operator=(const ExerciseCaseGrader&) = delete;

  /// Every case graded, or grading stopped on a problem.
  bool done() const { return m_done; }
  /// Grades the next case; after the last, the verdict is in report().
  void gradeNext();
  /// Grades every case that is left.
  const GradeReport& gradeAll();
  std::size_t casesGraded() const { return m_report.cases.size(); }
  std::size_t caseCount() const { return m_exercise.cases.size(); }

  /// What was found so far; the verdict once done().
  const GradeReport& report() const { return m_report; }
  /// The first failing case's pictures (Options::keepFailingImages).
  const std::vector<FailingCaseImages>& failingImages() const { return m_images; }

 private:
  void finish();
  void stop(GradeReport report);

  Exercise m_exercise;
  Options m_options;
  std::unique_ptr<SceneRenderer> m_ownReference;
  SceneRenderer* m_reference = nullptr;  // m_ownReference's, or the caller's
  std::unique_ptr<SceneRenderer> m_student;
  MeshLibrary m_meshes;
  GradeReport m_report;
  std::vector<FailingCaseImages> m_images;
  bool m_done = false;
};

/// The scene drawn so that each object is one flat grey level of its own
/// (ambient only, k_a = level) on black: the objects' coverage, object by
/// object, in the same pixels the lit renders cover.
Scene coverageScene(Scene scene);

/// The pixels grading compares (1, else 0; top row first): covered by an
/// object in `coverage` (coverageScene's picture), and every pixel within
/// `margin` (in x and y) covered by the same object.
std::vector<std::uint8_t> interiorMask(const RgbaImage& coverage, int margin);

/// A report whose outcome is Refused: the problems checkStudentCode found.
GradeReport refusedGradeReport(std::vector<StudentCodeProblem> problems, std::string_view studentFileName);

}  // namespace lightlab
