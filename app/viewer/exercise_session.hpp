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
#include <memory>
#include <optional>
#include <string>
#include <utility>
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
/// settings folder), the live check of each edit, the student's program
/// built in the viewer's context once a version ran, the view (yours |
/// reference, the difference, either alone), Grade and its verdict,
/// "Download my function" and a .glsl file loaded into the editor. The
/// panel is ui/exercise_panel; the grading is lent by the platform's entry
/// point (viewer/exercise_grading.hpp: the desktop's process, the page's
/// own context).
///
/// Checks and grades are ExerciseGradeJobs polled once a loop turn
/// (update()) on the UI thread: the desktop's wait for a process on a
/// worker thread, the page's grade a few cases a turn in its context
/// (secondsToNextUpdate is then 0, so the loop comes round at once).
class ExerciseSession {
 public:
  /// The parts of the viewer an exercise uses, lent for each call.
  struct Viewer {
    Notices& notices;
    double now;
  };
  /// What the session calls back into the viewer, set once.
  struct Hooks {
    /// A job drew offscreen in the viewer's context: bind the window's framebuffer again.
    std::function<void()> drewOffscreen;
    /// The work was written into the work folder (the browser copies it into its storage).
    std::function<void()> workWritten;
  };

  ExerciseSession();
  ~ExerciseSession();
  ExerciseSession(const ExerciseSession&) = delete;
  ExerciseSession& operator=(const ExerciseSession&) = delete;

  /// The platform's grading (without one, nothing is checked or graded).
  void setGrading(std::unique_ptr<ExerciseGrading> grading);
  bool available() const { return m_grading != nullptr; }
  /// Where the students' work is kept: the settings folder's exercises/.
  void setWorkFolder(std::filesystem::path folder) { m_workFolder = std::move(folder); }
  void setHooks(Hooks hooks) { m_hooks = std::move(hooks); }
  /// Work of an exercise from a file is kept by the file's name, not its
  /// path: the browser copies each picked file into a new folder
  /// (/uploads/N/), so the path differs every time it is opened.
  void setFilesKeptByName(bool byName) { m_filesKeptByName = byName; }

  /// Opens `exercise`, read from `input` (builtin:ID or a file's path, which
  /// names the kept work). The caller shows scene(0).
  void open(const Viewer& v, const std::string& input, Exercise exercise);
  bool active() const { return m_exercise.has_value(); }
  /// Keeps the work and closes; checks still running end on their own.
  void close(const Viewer& v);
  const Exercise* exercise() const { return m_exercise ? &*m_exercise : nullptr; }
  /// What the open exercise was read from: builtin:ID or its file's path.
  const std::string& input() const { return m_input; }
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

  /// Grade (the button, Ctrl+Shift+Enter): the verdict of the editor's text.
  /// The live check grades the same cases with the same grader, so when it
  /// has already settled this text (passed, failed, refused or did not
  /// compile) its result is the verdict at once, and a check of this text
  /// still running becomes the verdict when it ends; only otherwise (no
  /// check of this text, or one that timed out or failed to run) does a
  /// grade of its own start.
  void grade(const Viewer& v);

  /// Writes the work now (the viewer closing). nullopt or why not.
  std::optional<std::string> keep();

  /// A student's function from a .glsl file (opened or dropped) into the
  /// editor of the open exercise, checked at once; the text it replaces is
  /// kept beside the work. False, with the reason as an error notice, when
  /// no exercise is open or the file cannot be read.
  bool loadFunction(const Viewer& v, const std::filesystem::path& file);
  /// "Download my function": the name to save it as (the seam's, e.g.
  /// specularTerm.glsl, the file a student hands in), asked for in the
  /// panel; the viewer takes it with takeDownloadAsked() and writes the
  /// chosen path with saveFunction().
  std::string functionFileName() const;
  bool takeDownloadAsked() { return std::exchange(m_downloadAsked, false); }
  /// Writes the editor's text to `path`. nullopt or why not.
  std::optional<std::string> saveFunction(const std::filesystem::path& path) const;
  /// Frees the GL objects; call while the context is current.
  void releaseGl();

  /// The live check's state, for tests and the status line.
  const ExerciseLiveCheck& liveCheck() const { return m_live; }
  const ExerciseUi& ui() const { return m_ui; }
  /// Where the open exercise's work is kept.
  const std::filesystem::path& workFile() const { return m_work.file(); }

 private:
  void startCheck(const Viewer& v);
  void collect(const Viewer& v);
  void buildStudentProgram();
  void fillUi();
  void wordVerdict();
  void keepWork(const Viewer& v);

  bool pollJobs(const Viewer& v);
  std::unique_ptr<ExerciseGradeJob> startJob(const std::string& code, double seconds);

  std::unique_ptr<ExerciseGrading> m_grading;
  std::filesystem::path m_workFolder;
  Hooks m_hooks;
  bool m_filesKeptByName = false;

  std::optional<Exercise> m_exercise;
  std::string m_input;
  ExerciseWork m_work;
  ExerciseLiveCheck m_live;
  ExerciseUi m_ui;
  double m_lastKept = 0.0;
  std::optional<std::size_t> m_caseToShow;  // the failing case after Grade, or the student's choice

  std::unique_ptr<ExerciseGradeJob> m_checkJob;
  std::unique_ptr<ExerciseGradeJob> m_gradeJob;
  std::optional<ExerciseGradeResult> m_checkResult;  // polled, collected next
  std::optional<ExerciseGradeResult> m_gradeResult;
  std::string m_gradingText;                    // what the running grade is of
  bool m_gradeAwaitsCheck = false;              // the running check is of m_gradingText
  std::string m_gradedText;                     // what the verdict shown is of
  std::optional<ExerciseGradeResult> m_graded;  // the verdict shown, worded again when the language changes
  int m_gradedLanguage = -1;                    // i18n::languageGeneration() it was worded in
  std::vector<std::unique_ptr<ExerciseGradeJob>> m_abandoned;  // of a closed exercise, left to end
  bool m_downloadAsked = false;

  std::unique_ptr<SceneRenderer> m_student;  // the drawn version, in the viewer's context
  std::string m_studentBuildError;           // why the drawn version did not build here
  std::unique_ptr<DifferenceRenderer> m_difference;
  bool m_differenceFailed = false;
};

}  // namespace lightlab
