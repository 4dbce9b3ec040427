#include "viewer/exercise_session.hpp"

#include "io/atomic_file.hpp"
#include "render/comparison_renderer.hpp"
#include "render/exercise_program.hpp"
#include "scene_input.hpp"
#include "ui/notices.hpp"

#include "lightlab/builtin_exercises.hpp"
#include "lightlab/formatted.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string_view>

namespace lightlab {

namespace fs = std::filesystem;
using i18n::tr;
using i18n::trNoop;

namespace {

// The grader's default time limit (headless/exercise_grader.hpp), for the
// live check as for Grade: its process starts, makes an EGL context and
// compiles before it renders, which takes seconds on a loaded machine, and a
// tighter limit would call sound code an endless loop.
constexpr double kLiveCheckSeconds = 10.0;
constexpr double kGradeSeconds = 10.0;
// The work is written at most this often while the student types (and
// always when a check starts, on close and at exit).
constexpr double kKeepEverySeconds = 2.0;
// The difference view's gain: the grader's tolerance is 3/255, which the
// heat map at gain 1 would not show.
constexpr float kDifferenceGain = 8.0f;

std::string capitalised(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') {
    text[0] = static_cast<char>(text[0] - 'a' + 'A');
  }
  return text;
}

// A case's detail in `wording` (tests' fakes give details without measures).
std::string caseDetailOf(const ExerciseGradeResult& r, std::size_t i, Wording wording) {
  return i < r.measures.size() ? caseDetail(r.measures[i], wording) : r.cases[i].detail;
}

// The panel's verdict (translated) or the one printed for tests (English).
// The grader's messages, hints and compiler errors stay as they come.
std::string verdictOf(const ExerciseGradeResult& r, Wording wording) {
  const bool english = wording == Wording::English;
  switch (r.kind) {
    case ExerciseGradeResult::Kind::Passed: {
      const long n = static_cast<long>(r.cases.size());
      return formatted(english ? (n == 1 ? "All %zu case pass" : "All %zu cases pass")
                               : i18n::trn("All %zu case pass", "All %zu cases pass", n),
                       r.cases.size());
    }
    case ExerciseGradeResult::Kind::Failed:
      if (r.message.empty() && r.firstFailing < r.cases.size()) {
        const ExerciseCaseLine& c = r.cases[r.firstFailing];
        // TRANSLATORS: the case's number and name, then what is wrong with it.
        const std::string name = english ? c.name : shownText(c.name);
        return formatted(worded(wording, trNoop("Case %zu (%s) fails: %s")), r.firstFailing + 1, name.c_str(),
                         caseDetailOf(r, r.firstFailing, wording).c_str());
      }
      if (!english && r.firstFailing < r.cases.size() && r.firstFailing < r.measures.size()) {
        // The grader's message, its hint and case name in the reader's language (the English is
        // app/render/exercise_case_grader's: hint (case N, "name")).
        // TRANSLATORS: the failing case's hint, then its number and name.
        return formatted(tr("%s (case %zu, \"%s\")"), capitalised(shownText(r.measures[r.firstFailing].hint)).c_str(),
                         r.firstFailing + 1, shownText(r.cases[r.firstFailing].name).c_str());
      }
      return capitalised(r.message);  // the grader's: it names the case and gives its hint
    case ExerciseGradeResult::Kind::Refused:
    case ExerciseGradeResult::Kind::CompileError: {
      const bool refused = r.kind == ExerciseGradeResult::Kind::Refused;
      if (r.errors.empty()) {
        return worded(wording, refused ? trNoop("Refused") : trNoop("Does not compile"));
      }
      // TRANSLATORS: then the line of the student's function and the checker's or compiler's message.
      const ExerciseLineError& e = r.errors.front();
      if (e.line > 0) {
        return formatted(
            worded(wording, refused ? trNoop("Refused: line %d: %s") : trNoop("Does not compile: line %d: %s")), e.line,
            e.message.c_str());
      }
      return formatted(worded(wording, refused ? trNoop("Refused: %s") : trNoop("Does not compile: %s")),
                       e.message.c_str());
    }
    case ExerciseGradeResult::Kind::TimedOut:
    case ExerciseGradeResult::Kind::Error: break;
  }
  return r.message.empty() ? std::string(worded(wording, trNoop("Grading failed"))) : r.message;
}

// A result that grading the same text again would repeat: a time limit or a
// grader that did not run can go otherwise on a second try.
bool settles(const ExerciseGradeResult& r) {
  switch (r.kind) {
    case ExerciseGradeResult::Kind::Passed:
    case ExerciseGradeResult::Kind::Failed:
    case ExerciseGradeResult::Kind::Refused:
    case ExerciseGradeResult::Kind::CompileError: return true;
    case ExerciseGradeResult::Kind::TimedOut:
    case ExerciseGradeResult::Kind::Error: break;
  }
  return false;
}

// core's outcomeName for the same outcome: "passed", "failed", "refused"...
std::string_view outcomeWord(ExerciseGradeResult::Kind kind) {
  switch (kind) {
    case ExerciseGradeResult::Kind::Passed: return outcomeName(GradeOutcome::Passed);
    case ExerciseGradeResult::Kind::Failed: return outcomeName(GradeOutcome::Failed);
    case ExerciseGradeResult::Kind::Refused: return outcomeName(GradeOutcome::Refused);
    case ExerciseGradeResult::Kind::CompileError: return outcomeName(GradeOutcome::CompileError);
    case ExerciseGradeResult::Kind::TimedOut: return outcomeName(GradeOutcome::TimedOut);
    case ExerciseGradeResult::Kind::Error: break;
  }
  return outcomeName(GradeOutcome::Error);
}

// A .glsl file bigger than this is not a function to load into the editor.
constexpr std::uintmax_t kMaxLoadedFunctionBytes = std::uintmax_t{1024} * 1024;

void caption(ImDrawList* draw, ImVec2 at, const char* text) {
  draw->AddText(ImVec2(at.x + 1.0f, at.y + 1.0f), IM_COL32(0, 0, 0, 200), text);
  draw->AddText(at, IM_COL32(255, 255, 255, 235), text);
}

}  // namespace

std::optional<ExerciseParseResult> readExerciseInput(const std::string& input) {
  if (input.starts_with(kBuiltinPrefix)) {
    if (!findBuiltinExercise(std::string_view(input).substr(kBuiltinPrefix.size()))) {
      return std::nullopt;  // a built-in scene or lesson, or an unknown id the scene reader explains
    }
    return loadExercise(input);
  }
  const fs::path path(input);
  if (path.extension() != ".json") {
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return std::nullopt;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("replaces") || !j.contains("cases")) {
    return std::nullopt;  // a scene or a lesson (or broken JSON, which the scene reader explains)
  }
  return loadExerciseFile(path);
}

ExerciseSession::ExerciseSession() = default;

// The desktop's jobs wait for their processes as they go (within the time limit).
ExerciseSession::~ExerciseSession() = default;

void ExerciseSession::setGrading(std::unique_ptr<ExerciseGrading> grading) {
  m_grading = std::move(grading);
}

void ExerciseSession::open(const Viewer& v, const std::string& input, Exercise exercise) {
  if (active()) {
    close(v);
  }
  std::string origin;
  if (!input.starts_with(kBuiltinPrefix)) {
    std::error_code ec;
    origin = fs::absolute(fs::path(input), ec).lexically_normal().string();
  }
  const std::string keyOrigin = m_filesKeptByName && !origin.empty() ? fs::path(origin).filename().string() : origin;
  std::string problem;
  m_work = ExerciseWork::open(m_workFolder, exerciseWorkKey(exercise.id, keyOrigin), exercise.stub, &problem);
  if (!problem.empty()) {
    v.notices.error(problem, v.now);
  }
  m_input = origin.empty() ? input : origin;  // the grading process may start in another folder
  m_live.reset(v.now);
  m_ui = ExerciseUi();
  m_ui.open = true;
  m_ui.title = exercise.title;
  m_ui.task = exercise.task;
  m_ui.text = m_work.text();
  for (const ExerciseCase& c : exercise.cases) {
    m_ui.caseNames.push_back(c.name);
  }
  m_gradedText.clear();
  m_student.reset();
  m_studentBuildError.clear();
  m_exercise = std::move(exercise);
  m_lastKept = v.now;
  std::cout << "exercise: opened " << m_exercise->id << " (" << m_exercise->cases.size() << " cases); work in "
            << m_work.file().string() << std::endl;
}

void ExerciseSession::close(const Viewer& v) {
  if (!active()) {
    return;
  }
  keepWork(v);
  for (auto* job : {&m_checkJob, &m_gradeJob}) {
    // The page's stop here (their results are not wanted); a process runs to its end.
    if (*job && !(*job)->drawsInViewerContext()) {
      m_abandoned.push_back(std::move(*job));
    }
    job->reset();
  }
  m_checkResult.reset();
  m_gradeResult.reset();
  m_gradeAwaitsCheck = false;
  m_ui.grading = false;
  m_exercise.reset();
  m_ui = ExerciseUi();
  m_graded.reset();
  m_live = ExerciseLiveCheck();
  m_student.reset();
}

const Scene& ExerciseSession::scene(std::size_t index) const {
  return m_exercise->cases[std::min(index, m_exercise->cases.size() - 1)].scene;
}

fs::path ExerciseSession::folder() const {
  std::error_code ec;
  if (m_input.starts_with(kBuiltinPrefix)) {
    return fs::current_path(ec);
  }
  return fs::absolute(fs::path(m_input), ec).parent_path();
}

void ExerciseSession::keepWork(const Viewer& v) {
  const bool unkept = m_work.unkept();
  if (auto problem = m_work.keep()) {
    v.notices.error(*problem, v.now);
  } else if (unkept && m_hooks.workWritten) {
    m_hooks.workWritten();
  }
  m_lastKept = v.now;
}

std::optional<std::string> ExerciseSession::keep() {
  const bool unkept = m_work.unkept();
  auto problem = m_work.keep();
  if (!problem && unkept && m_hooks.workWritten) {
    m_hooks.workWritten();
  }
  return problem;
}

std::unique_ptr<ExerciseGradeJob> ExerciseSession::startJob(const std::string& code, double seconds) {
  try {
    return m_grading->start(*m_exercise, m_input, code, seconds);
  } catch (const std::exception& e) {
    std::cerr << "lightlab: exercise: grading did not start: " << e.what() << "\n";
    return nullptr;
  }
}

void ExerciseSession::startCheck(const Viewer& v) {
  keepWork(v);
  m_live.start(m_work.text());
  m_checkJob = startJob(m_work.text(), kLiveCheckSeconds);
  if (!m_checkJob) {
    ExerciseGradeResult r;
    r.message = tr("grading did not start");
    m_checkResult = r;
  }
}

// Each job's share of this turn; true when one drew in the viewer's context.
bool ExerciseSession::pollJobs(const Viewer&) {
  bool drew = false;
  const auto pollOne = [&drew](std::unique_ptr<ExerciseGradeJob>& job, std::optional<ExerciseGradeResult>& out) {
    if (!job) {
      return;
    }
    drew = drew || job->drawsInViewerContext();
    if (auto r = job->poll()) {
      out = std::move(*r);
      job.reset();
    }
  };
  pollOne(m_checkJob, m_checkResult);
  pollOne(m_gradeJob, m_gradeResult);
  std::erase_if(m_abandoned, [](std::unique_ptr<ExerciseGradeJob>& job) { return job->poll().has_value(); });
  return drew;
}

void ExerciseSession::grade(const Viewer& v) {
  if (!available() || m_ui.grading) {
    return;
  }
  keepWork(v);
  m_gradingText = m_ui.text;
  m_ui.grading = true;
  const bool checkOfThisText = m_live.checkedSource() == m_gradingText;
  if (checkOfThisText && m_checkJob) {
    m_gradeAwaitsCheck = true;
  } else if (checkOfThisText && m_live.last() && settles(*m_live.last())) {
    m_gradeResult = *m_live.last();  // collected on the next turn
  } else {
    m_gradeJob = startJob(m_gradingText, kGradeSeconds);
    m_ui.grading = m_gradeJob != nullptr;
  }
}

void ExerciseSession::collect(const Viewer& v) {
  if (m_checkResult) {
    const ExerciseGradeResult r = std::move(*m_checkResult);
    m_checkResult.reset();
    m_live.finish(r);
    std::cout << "exercise: checked " << m_live.checkedSource().size() << " bytes in "
              << std::lround(r.seconds * 1000.0)
              << " ms: " << (r.ran() ? "runs, drawn" : verdictOf(r, Wording::English)) << std::endl;
    if (std::exchange(m_gradeAwaitsCheck, false)) {
      if (settles(r)) {
        m_gradeResult = r;
      } else {
        m_gradeJob = startJob(m_gradingText, kGradeSeconds);
        m_ui.grading = m_gradeJob != nullptr;
      }
    }
  }
  if (m_gradeResult) {
    const ExerciseGradeResult r = std::move(*m_gradeResult);
    m_gradeResult.reset();
    m_ui.grading = false;
    m_ui.graded = true;
    m_ui.allPass = r.kind == ExerciseGradeResult::Kind::Passed;
    m_graded = r;
    wordVerdict();
    m_gradedText = m_gradingText;
    if (r.kind == ExerciseGradeResult::Kind::Failed && r.firstFailing < r.cases.size()) {
      m_caseToShow = r.firstFailing;  // the failing case's scene, to look at
    }
    std::cout << "exercise: graded: " << verdictOf(r, Wording::English) << std::endl;
    // The same verdict for tests that compare it with `lightlab grade --json`.
    std::cout << "exercise: outcome " << outcomeWord(r.kind) << " first failing case "
              << (r.firstFailing < r.cases.size() ? r.firstFailing + 1 : 0) << " of " << r.cases.size() << std::endl;
    v.notices.info(formatted(tr("Graded: %s"), m_ui.verdict.c_str()), v.now);
  }
}

bool ExerciseSession::update(const Viewer& v) {
  if (m_grading) {
    m_grading->beginTurn();
  }
  if (pollJobs(v) && m_hooks.drewOffscreen) {
    m_hooks.drewOffscreen();
  }
  if (!active()) {
    return false;
  }
  const ExerciseLiveCheck::Phase before = m_live.phase();
  const bool wasGrading = m_ui.grading;
  collect(v);
  if (available() && m_live.due(v.now)) {
    startCheck(v);
  } else if (m_work.unkept() && v.now - m_lastKept >= kKeepEverySeconds) {
    keepWork(v);
  }
  return m_live.phase() != before || wasGrading != m_ui.grading;
}

double ExerciseSession::secondsToNextUpdate(double now) const {
  double t = -1.0;
  const auto earliest = [&t](double s) {
    if (s >= 0.0) {
      t = t < 0.0 ? s : std::min(t, s);
    }
  };
  for (const ExerciseGradeJob* job : {m_checkJob.get(), m_gradeJob.get()}) {
    if (job) {
      earliest(job->secondsToNextPoll());
    }
  }
  for (const auto& job : m_abandoned) {
    earliest(job->secondsToNextPoll());
  }
  if (m_checkResult || m_gradeResult) {
    earliest(0.0);
  }
  if (!active()) {
    return t;
  }
  earliest(available() ? m_live.secondsToDue(now) : -1.0);
  if (m_work.unkept()) {
    earliest(std::max(0.0, m_lastKept + kKeepEverySeconds - now));
  }
  return t;
}

// The verdict and the cases' details in the current language.
void ExerciseSession::wordVerdict() {
  const ExerciseGradeResult& r = *m_graded;
  m_ui.verdict = verdictOf(r, Wording::Translated);
  m_ui.cases = r.cases;
  for (std::size_t i = 0; i < m_ui.cases.size(); ++i) {
    m_ui.cases[i].detail = caseDetailOf(r, i, Wording::Translated);
  }
  m_gradedLanguage = i18n::languageGeneration();
}

void ExerciseSession::fillUi() {
  if (m_graded && m_ui.graded && m_gradedLanguage != i18n::languageGeneration()) {
    wordVerdict();
  }
  m_ui.liveAvailable = available();
  m_ui.anyDrawn = m_student != nullptr;
  m_ui.gradedIsCurrent = m_gradedText == m_ui.text;
  m_ui.errors.clear();
  m_ui.liveMessage.clear();
  const auto& problem = m_live.problem();
  if (problem && problem->hasLineErrors()) {
    m_ui.errors = problem->errors;
  }
  switch (m_live.phase()) {
    case ExerciseLiveCheck::Phase::Waiting: m_ui.live = ExerciseLiveStatus::Waiting; return;
    case ExerciseLiveCheck::Phase::Checking: m_ui.live = ExerciseLiveStatus::Checking; return;
    case ExerciseLiveCheck::Phase::Idle: break;
  }
  if (problem) {
    switch (problem->kind) {
      case ExerciseGradeResult::Kind::Refused: m_ui.live = ExerciseLiveStatus::Refused; break;
      case ExerciseGradeResult::Kind::CompileError: m_ui.live = ExerciseLiveStatus::CompileError; break;
      case ExerciseGradeResult::Kind::TimedOut:
        m_ui.live = ExerciseLiveStatus::TimedOut;
        m_ui.liveMessage = problem->message;
        break;
      default:
        m_ui.live = ExerciseLiveStatus::Failed;
        m_ui.liveMessage = problem->message;
        break;
    }
    return;
  }
  if (!m_studentBuildError.empty()) {
    m_ui.live = ExerciseLiveStatus::Failed;
    m_ui.liveMessage =
        formatted(tr("it ran in the check but does not build in this window: %s"), m_studentBuildError.c_str());
    return;
  }
  m_ui.live = m_live.drawn() == m_ui.text ? ExerciseLiveStatus::Drawn : ExerciseLiveStatus::Waiting;
}

float ExerciseSession::panel(const Viewer& v, float top, bool presentation, std::optional<std::size_t>* showCase,
                             bool* closeAsked) {
  if (!active()) {
    return 0.0f;
  }
  fillUi();
  ExerciseActions actions;
  const float width = exercisePanel(m_ui, actions, top, presentation);
  static const bool logLayout = std::getenv("LIGHTLAB_E2E_LOG") != nullptr;
  if (logLayout) {
    static std::string logged;
    const std::string line = "exercise: layout editor " + std::to_string(std::lround(m_ui.editorX)) + " " +
                             std::to_string(std::lround(m_ui.editorY)) + " grade " +
                             std::to_string(std::lround(m_ui.gradeX)) + " " + std::to_string(std::lround(m_ui.gradeY));
    if (line != logged) {
      std::cout << line << std::endl;
      logged = line;
    }
  }
  if (actions.edited) {
    m_work.setText(m_ui.text);
    m_live.edited(v.now);
  }
  if (actions.checkNow) {
    m_live.checkNow(v.now);
  }
  if (actions.resetToStub) {
    if (auto problem = m_work.resetToStub()) {
      v.notices.error(*problem, v.now);
    } else {
      m_ui.text = m_work.text();
      m_live.checkNow(v.now);
      keepWork(v);
      v.notices.info(m_work.keptBeside().empty()
                         ? std::string(tr("Reset to the stub"))
                         : formatted(tr("Reset to the stub; your previous text is in %s"), m_work.keptBeside().c_str()),
                     v.now);
    }
  }
  if (actions.grade) {
    grade(v);
  }
  if (actions.download) {
    m_downloadAsked = true;
  }
  if (actions.showCase) {
    m_caseToShow = actions.showCase;
  }
  if (m_caseToShow) {
    m_ui.shownCase = std::min(*m_caseToShow, m_exercise->cases.size() - 1);
    *showCase = m_ui.shownCase;
    m_caseToShow.reset();
  }
  *closeAsked = actions.close;
  return width;
}

void ExerciseSession::viewCaptions(const ViewRect& view) const {
  if (!active()) {
    return;
  }
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const float pad = ImGui::GetFontSize() * 0.5f;
  const ImVec2 at(view.x + pad, view.y + pad);
  if (!m_student) {
    caption(draw, at, tr("Reference (yours is drawn once it compiles and runs in time)"));
    return;
  }
  switch (m_ui.view) {
    case ExerciseView::Split: {
      const float x = view.x + std::round(m_ui.divider * view.width);
      draw->AddLine(ImVec2(x, view.y), ImVec2(x, view.y + view.height), IM_COL32(255, 255, 255, 200), 2.0f);
      caption(draw, at, tr("Yours"));
      const char* reference = tr("Reference");
      caption(draw, ImVec2(std::max(x + pad, view.x + view.width - pad - ImGui::CalcTextSize(reference).x), at.y),
              reference);
      break;
    }
    case ExerciseView::Difference:
      // TRANSLATORS: a formula, |yours − reference| × 8, then what it shows.
      caption(draw, at, tr("|yours \u2212 reference| \u00d7 8: black where they agree"));
      break;
    case ExerciseView::Yours: caption(draw, at, tr("Yours")); break;
    case ExerciseView::Reference: caption(draw, at, tr("Reference")); break;
  }
}

void ExerciseSession::buildStudentProgram() {
  if (!m_live.takeDrawnChanged() || !m_live.drawn() || !m_exercise) {
    return;
  }
  std::string error;
  const auto source = exerciseShaderSource(ShaderFileSource::fromEnvironment(), m_exercise->seam(), *m_live.drawn(),
                                           "student.glsl", &error);
  std::unique_ptr<SceneRenderer> renderer = source ? SceneRenderer::create(*source, &error) : nullptr;
  if (!renderer) {
    m_studentBuildError = error;
    std::cerr << "lightlab: exercise: your function ran in the check but does not build in the window:\n"
              << error << "\n";
    return;
  }
  m_studentBuildError.clear();
  m_student = std::move(renderer);
}

RenderReport ExerciseSession::draw(SceneRenderer& reference, const Scene& scene, const Camera& camera,
                                   MeshLibrary& meshes, const fs::path& baseFolder, Viewport viewport,
                                   const RenderOptions& options) {
  buildStudentProgram();
  if (!m_student) {
    return reference.draw(scene, camera, meshes, baseFolder, viewport, options);
  }
  SceneRenderer& yours = *m_student;
  switch (m_ui.view) {
    case ExerciseView::Split:
      return drawSplit(yours, scene, reference, scene, camera, meshes, baseFolder, viewport, options,
                       static_cast<int>(std::lround(m_ui.divider * static_cast<float>(viewport.width))));
    case ExerciseView::Difference:
      if (!m_difference && !m_differenceFailed) {
        std::string error;
        m_difference = DifferenceRenderer::create(ShaderFileSource::fromEnvironment(), &error);
        if (!m_difference) {
          std::cerr << "lightlab: exercise: the difference view: " << error << "\n";
          m_differenceFailed = true;
        }
      }
      if (m_difference) {
        return m_difference->draw(yours, scene, reference, scene, camera, meshes, baseFolder, viewport, options,
                                  kDifferenceGain);
      }
      return yours.draw(scene, camera, meshes, baseFolder, viewport, options);
    case ExerciseView::Yours: return yours.draw(scene, camera, meshes, baseFolder, viewport, options);
    case ExerciseView::Reference: break;
  }
  return reference.draw(scene, camera, meshes, baseFolder, viewport, options);
}

void ExerciseSession::releaseGl() {
  for (auto* job : {&m_checkJob, &m_gradeJob}) {
    if (*job && (*job)->drawsInViewerContext()) {
      job->reset();
    }
  }
  m_student.reset();
  m_difference.reset();
}

bool ExerciseSession::loadFunction(const Viewer& v, const fs::path& file) {
  const std::string name = file.filename().string();
  if (!active()) {
    v.notices.error(formatted(tr("Not loaded: %s is a student's function for a shader exercise; open the exercise "
                                 "first (Scenes \u25b8 Exercises), then open or drop the file again"),
                              name.c_str()),
                    v.now);
    return false;
  }
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size > kMaxLoadedFunctionBytes) {
    v.notices.error(ec ? formatted(tr("Not loaded: %s cannot be read (%s)"), name.c_str(), ec.message().c_str())
                       : formatted(tr("Not loaded: %s is %ju KB, far more than one function"), name.c_str(),
                                   static_cast<std::uintmax_t>(size / 1024)),
                    v.now);
    return false;
  }
  std::ifstream in(file, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) {
    v.notices.error(formatted(tr("Not loaded: %s cannot be read"), name.c_str()), v.now);
    return false;
  }
  const std::string before = m_work.text();
  if (auto problem = m_work.load(std::move(text))) {
    v.notices.error(*problem, v.now);
    return false;
  }
  m_ui.text = m_work.text();
  m_live.checkNow(v.now);
  keepWork(v);
  std::cout << "exercise: loaded " << name << " (" << m_ui.text.size() << " bytes) into the editor" << std::endl;
  // TRANSLATORS: the file's name, then the exercise's title.
  v.notices.info(m_work.keptBeside().empty()
                     ? formatted(tr("Loaded %s into the editor of \"%s\""), name.c_str(), m_exercise->title.c_str())
                     : formatted(tr("Loaded %s into the editor of \"%s\"; your previous text is in %s"), name.c_str(),
                                 m_exercise->title.c_str(), m_work.keptBeside().c_str()),
                 v.now);
  return true;
}

std::string ExerciseSession::functionFileName() const {
  return m_exercise ? m_exercise->replaces + ".glsl" : std::string("function.glsl");
}

std::optional<std::string> ExerciseSession::saveFunction(const fs::path& path) const {
  return writeTextAtomically(path, m_ui.text);
}

}  // namespace lightlab
