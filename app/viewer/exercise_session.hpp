#pragma once

#include "render/scene_renderer.hpp"
#include "ui/exercise_panel.hpp"
#include "ui/ui_state.hpp"
#include "viewer/exercise_grading.hpp"
#include "viewer/exercise_live_check.hpp"
#include "viewer/exercise_work.hpp"

#include "lightlab/exercise.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

class DifferenceRenderer;
class Notices;

/// The exercise named by `input`, read; nullopt when it names none (a
/// scene, a lesson, a model: their readers say why): builtin:exercise-ID of
/// a built-in exercise, or a .json file whose top level has "replaces" and
/// "cases" (docs/exercise-format.md).
std::optional<ExerciseParseResult> readExerciseInput(const std::string& input);

/// The open shader exercise in the viewer: the student's work (kept in the
/// settings folder), the live check of each edit in the grader's child
/// process, the student's program built in the viewer's context once a
/// version ran there in time, the view (yours | reference, the difference,
/// either alone), Grade and its verdict. The panel is ui/exercise_panel;
/// the grading is lent by the desktop (viewer/exercise_grading.hpp).
///
/// Threads: checks and grades run on worker threads (std::async), each
/// blocking on the grader's child; everything else, the GL work included,
/// on the UI thread, which looks for their results while they run
/// (secondsToNextUpdate).
class ExerciseSession {
 public:
  /// The parts of the viewer an exercise uses, lent for each call.
  struct Viewer {
    Notices& notices;
    double now;
  };

  ExerciseSession();
  ~ExerciseSession();
  ExerciseSession(const ExerciseSession&) = delete;
  ExerciseSession& operator=(const ExerciseSession&) = delete;

  /// The desktop's grading (none in the browser: the menu says so).
  void setGrading(std::unique_ptr<ExerciseGrading> grading);
  bool available() const { return m_grading != nullptr; }
  /// Where the students' work is kept: the settings folder's exercises/.
  void setWorkFolder(std::filesystem::path folder) { m_workFolder = std::move(folder); }

  /// Opens `exercise`, read from `input` (builtin:ID or a file's path, which
  /// names the kept work). The caller shows scene(0).
  void open(const Viewer& v, const std::string& input, Exercise exercise);
  bool active() const { return m_exercise.has_value(); }
  /// Keeps the work and closes; checks still running end on their own.
  void close(const Viewer& v);
  const Exercise* exercise() const { return m_exercise ? &*m_exercise : nullptr; }
  /// The scene of case `index` (the view shows one at a time) and its folder.
  const Scene& scene(std::size_t index) const;
  std::filesystem::path folder() const;

  /// Once a loop turn: collects finished checks, starts a due one, keeps
  /// the work. True when something changed that should be drawn.
  bool update(const Viewer& v);
  /// Seconds until update() has something to do by itself (a pause in
  /// typing ending, a worker to look at); negative when nothing.
  double secondsToNextUpdate(double now) const;

  /// The panel, down the left from `top`; returns its width. A case to
  /// show, when the student asked for one, goes to `showCase`.
  float panel(const Viewer& v, float top, bool presentation, std::optional<std::size_t>* showCase, bool* closeAsked);
  /// The captions over the view ("Yours" | "Reference"), with ImGui.
  void viewCaptions(const ViewRect& view) const;

  /// Draws the view as the panel's View choice says, into the bound
  /// framebuffer: `reference` is the viewer's renderer (the shipped shaders).
  RenderReport draw(SceneRenderer& reference, const Scene& scene, const Camera& camera, MeshLibrary& meshes,
                    const std::filesystem::path& baseFolder, Viewport viewport, const RenderOptions& options);

  /// Writes the work now (the viewer closing). nullopt or why not.
  std::optional<std::string> keep();
  /// Frees the GL objects; call while the context is current.
  void releaseGl();

  /// The live check's state, for tests and the status line.
  const ExerciseLiveCheck& liveCheck() const { return m_live; }
  const ExerciseUi& ui() const { return m_ui; }

 private:
  void startCheck(const Viewer& v);
  void collect(const Viewer& v);
  void buildStudentProgram();
  void fillUi();
  void keepWork(const Viewer& v);

  std::unique_ptr<ExerciseGrading> m_grading;
  std::filesystem::path m_workFolder;

  std::optional<Exercise> m_exercise;
  std::string m_input;
  ExerciseWork m_work;
  ExerciseLiveCheck m_live;
  ExerciseUi m_ui;
  double m_lastKept = 0.0;
  std::optional<std::size_t> m_caseToShow;  // the failing case after Grade, or the student's choice

  std::future<ExerciseGradeResult> m_checkJob;
  std::future<ExerciseGradeResult> m_gradeJob;
  std::string m_gradingText;                                  // what the running grade is of
  std::string m_gradedText;                                   // what the verdict shown is of
  std::vector<std::future<ExerciseGradeResult>> m_abandoned;  // of a closed exercise, left to end

  std::unique_ptr<SceneRenderer> m_student;  // the drawn version, in the viewer's context
  std::string m_studentBuildError;           // why the drawn version did not build here
  std::unique_ptr<DifferenceRenderer> m_difference;
  bool m_differenceFailed = false;
};

}  // namespace lightlab
