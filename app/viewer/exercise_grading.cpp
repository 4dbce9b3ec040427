// The desktop's grading for the viewer: `lightlab grade --format json` run
// from this binary (headless/grade_process, which `lightlab grade --format
// csv` shares), which is headless/exercise_grader's child process with its
// time limit, waited for on a worker thread. The one viewer file that uses
// headless/ (desktop only; the browser build does not compile it).
#include "viewer/exercise_grading.hpp"

#include "headless/grade_process.hpp"

#include <chrono>
#include <future>
#include <thread>

namespace lightlab {

namespace {

ExerciseGradeResult failure(std::string message) {
  ExerciseGradeResult r;
  r.kind = ExerciseGradeResult::Kind::Error;
  r.message = std::move(message);
  return r;
}

// While a process runs, the loop looks for its result this often (the
// worker does not wake the window: it could outlive it by a moment).
constexpr double kPollSeconds = 0.05;

class DesktopGrading final : public ExerciseGrading {
 public:
  std::unique_ptr<ExerciseGradeJob> start(const Exercise&, const std::string& exerciseInput, const std::string& code,
                                          double seconds) override;

  static ExerciseGradeResult grade(const std::string& exerciseInput, const std::string& code, double seconds) {
    const auto start = std::chrono::steady_clock::now();
    ExerciseGradeResult r;
    try {
      r = run(exerciseInput, code, seconds);
    } catch (const std::exception& e) {
      // English: this is the worker thread, and tr() reads the catalogs on the thread that draws.
      r = failure(std::string("grading failed: ") + e.what());
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }

 private:
  static ExerciseGradeResult run(const std::string& exerciseInput, const std::string& code, double seconds) {
    GradeProcessResult r = runGradeProcess(exerciseInput, "/dev/stdin", code, seconds);
    switch (r.status) {
      case GradeProcessResult::Status::Reported: return exerciseGradeResult(r.report);
      case GradeProcessResult::Status::Overran: {
        ExerciseGradeResult timedOut;
        timedOut.kind = ExerciseGradeResult::Kind::TimedOut;
        timedOut.message = std::move(r.message);
        return timedOut;
      }
      case GradeProcessResult::Status::NotStarted:
      case GradeProcessResult::Status::NoReport: break;
    }
    return failure(std::move(r.message));
  }
};

// One grading process, waited for on its own thread; the UI thread only
// looks whether the result is in. Destroying the job waits for the thread,
// which the process's time limit bounds.
class ProcessJob final : public ExerciseGradeJob {
 public:
  ProcessJob(std::string input, std::string code, double seconds) {
    std::promise<ExerciseGradeResult> promise;
    m_result = promise.get_future();
    m_thread = std::thread(
        [input = std::move(input), code = std::move(code), seconds, promise = std::move(promise)]() mutable {
          promise.set_value(DesktopGrading::grade(input, code, seconds));
        });
  }
  ~ProcessJob() override {
    if (m_thread.joinable()) {
      m_thread.join();
    }
  }
  ProcessJob(const ProcessJob&) = delete;
  ProcessJob& operator=(const ProcessJob&) = delete;

  std::optional<ExerciseGradeResult> poll() override {
    if (!m_result.valid() || m_result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      return std::nullopt;
    }
    return m_result.get();
  }
  double secondsToNextPoll() const override { return kPollSeconds; }
  bool drawsInViewerContext() const override { return false; }

 private:
  std::future<ExerciseGradeResult> m_result;
  std::thread m_thread;
};

std::unique_ptr<ExerciseGradeJob> DesktopGrading::start(const Exercise&, const std::string& exerciseInput,
                                                        const std::string& code, double seconds) {
  return std::make_unique<ProcessJob>(exerciseInput, code, seconds);
}

}  // namespace

std::unique_ptr<ExerciseGrading> makeExerciseGrading() {
  return std::make_unique<DesktopGrading>();
}

}  // namespace lightlab
