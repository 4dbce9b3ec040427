#include "headless/exercise_grader.hpp"

#include "headless/egl_context.hpp"
#include "render/exercise_program.hpp"
#include "render/mesh_library.hpp"
#include "render/offscreen_render.hpp"
#include "render/scene_renderer.hpp"

#include "lightlab/image_comparison.hpp"

#include <nlohmann/json.hpp>

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace lightlab {

namespace {

using json = nlohmann::ordered_json;

std::string seconds(double s) {
  std::ostringstream out;
  out << s;
  return out.str();
}

std::string caseLabel(std::size_t index, const std::string& name) {
  return "case " + std::to_string(index + 1) + ", \"" + name + "\"";
}

// The scene drawn so that each object is one flat grey level of its own
// (ambient only, k_a = level) on black: the objects' coverage, object by
// object, in the same pixels the lit renders cover.
Scene coverageScene(Scene scene) {
  scene.background = glm::vec3(0.0f);
  Light light;
  light.type = LightType::Directional;
  light.direction = glm::vec3(0.0f, 1.0f, 0.0f);
  light.ambient = glm::vec3(1.0f);
  light.diffuse = glm::vec3(0.0f);
  light.specular = glm::vec3(0.0f);
  scene.lights = {light};
  scene.lighting.shading = ShadingMode::Fragment;
  scene.lighting.normalisation = SpecularNormalisation::None;
  const std::size_t count = scene.objects.size();
  const int step = std::max(1, static_cast<int>(255 / (count + 1)));
  for (std::size_t i = 0; i < count; ++i) {
    const int level = std::min(255, static_cast<int>(i + 1) * step);
    Material& m = scene.objects[i].material;
    m.ka = glm::vec3(static_cast<float>(level) / 255.0f);
    m.kd = glm::vec3(0.0f);
    m.ks = glm::vec3(0.0f);
  }
  return scene;
}

// Interior pixels: covered by an object, and every pixel within `margin`
// (in x and y) covered by the same object.
std::vector<std::uint8_t> interiorMask(const RgbaImage& coverage, int margin) {
  const int w = coverage.width;
  const int h = coverage.height;
  const auto id = [&](int x, int y) { return coverage.pixels[(static_cast<std::size_t>(y) * w + x) * 4]; };
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
  for (int y = margin; y < h - margin; ++y) {
    for (int x = margin; x < w - margin; ++x) {
      const std::uint8_t own = id(x, y);
      bool inside = own != 0;
      for (int dy = -margin; inside && dy <= margin; ++dy) {
        for (int dx = -margin; inside && dx <= margin; ++dx) {
          inside = id(x + dx, y + dy) == own;
        }
      }
      mask[static_cast<std::size_t>(y) * w + x] = inside ? 1 : 0;
    }
  }
  return mask;
}

GradeReport refusedReport(std::vector<StudentCodeProblem> problems, const GradeOptions& options) {
  GradeReport r;
  r.outcome = GradeOutcome::Refused;
  r.message = "refused before compiling: " + problems.front().describe(options.studentFileName);
  r.problems = std::move(problems);
  return r;
}

GradeReport compileErrorReport(const std::string& log, const GradeOptions& options) {
  GradeReport r;
  r.outcome = GradeOutcome::CompileError;
  r.compileLog = log;
  r.problems = studentProblemsFromLog(log, options.studentFileName);
  r.message = r.problems.empty() ? "does not compile (the errors are outside your function: see the log)"
                                 : "does not compile: " + r.problems.front().describe(options.studentFileName);
  return r;
}

GradeReport errorReport(std::string message) {
  GradeReport r;
  r.outcome = GradeOutcome::Error;
  r.message = std::move(message);
  return r;
}

// A draw's problems: a compile error of a program first built for this case
// (the renderer builds each variant on first use) or anything else.
std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) {
    out += (out.empty() ? "" : "\n") + l;
  }
  return out;
}

GradeReport gradeWithContext(const Exercise& exercise, std::string_view code, const GradeOptions& options) {
  std::string error;
  const ShaderFileSource shipped = ShaderFileSource::fromEnvironment();
  std::unique_ptr<SceneRenderer> reference = SceneRenderer::create(shipped, &error);
  if (!reference) {
    return errorReport("the shipped shaders do not build: " + error);
  }
  const std::optional<ShaderFileSource> source =
      exerciseShaderSource(shipped, exercise.seam(), code, options.studentFileName, &error);
  if (!source) {
    return errorReport(error);
  }
  std::unique_ptr<SceneRenderer> student = SceneRenderer::create(*source, &error);
  if (!student) {
    return compileErrorReport(error, options);
  }
  GradeReport report;
  MeshLibrary meshes;
  const int size = options.size;
  for (std::size_t i = 0; i < exercise.cases.size(); ++i) {
    const ExerciseCase& c = exercise.cases[i];
    RenderReport drawn;
    const auto coverage =
        renderOffscreen(*reference, coverageScene(c.scene), meshes, {}, size, size, {}, &drawn, &error);
    if (!coverage || !drawn.problems.empty()) {
      return errorReport(caseLabel(i, c.name) + ": " + (coverage ? joined(drawn.problems) : error));
    }
    const auto expected = renderOffscreen(*reference, c.scene, meshes, {}, size, size, {}, &drawn, &error);
    if (!expected || !drawn.problems.empty()) {
      return errorReport(caseLabel(i, c.name) + ": " + (expected ? joined(drawn.problems) : error));
    }
    const auto actual = renderOffscreen(*student, c.scene, meshes, {}, size, size, {}, &drawn, &error);
    if (!actual) {
      return errorReport(caseLabel(i, c.name) + ": " + error);
    }
    if (!drawn.problems.empty()) {
      return compileErrorReport(joined(drawn.problems), options);
    }
    const std::vector<std::uint8_t> mask = interiorMask(*coverage, kGradeSilhouetteMargin);
    const ImageComparison cmp = compareImages(expected->pixels, actual->pixels, size, size, kImageTolerance, mask);
    if (cmp.pixels == 0) {
      return errorReport(caseLabel(i, c.name) + ": its scene shows no object to compare (the exercise needs fixing)");
    }
    CaseResult result;
    result.name = c.name;
    result.passed = cmp.allWithin();
    result.pixels = cmp.pixels;
    result.shareWithin = cmp.shareWithin();
    result.worst = cmp.worst;
    if (!result.passed) {
      result.hint = c.hint;
    }
    report.cases.push_back(std::move(result));
  }
  const std::size_t failing = report.firstFailing();
  if (failing == report.cases.size()) {
    report.outcome = GradeOutcome::Passed;
    report.message = "passed all " + std::to_string(report.cases.size()) + " cases";
  } else {
    report.outcome = GradeOutcome::Failed;
    report.message = report.cases[failing].hint + " (" + caseLabel(failing, report.cases[failing].name) + ")";
  }
  return report;
}

json problemsJson(const std::vector<StudentCodeProblem>& problems) {
  json out = json::array();
  for (const StudentCodeProblem& p : problems) {
    out.push_back({{"line", p.line}, {"message", p.message}});
  }
  return out;
}

constexpr GradeOutcome kOutcomes[] = {GradeOutcome::Passed,       GradeOutcome::Failed,   GradeOutcome::Refused,
                                      GradeOutcome::CompileError, GradeOutcome::TimedOut, GradeOutcome::Error};

// Reads everything the child writes until it closes the pipe, or the
// deadline passes (false).
bool readUntilClosed(int fd, std::chrono::steady_clock::time_point deadline, std::string& out) {
  char buffer[4096];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      return false;
    }
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) {
      continue;
    }
    if (ready <= 0) {
      continue;
    }
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      return true;
    }
    out.append(buffer, static_cast<std::size_t>(n));
  }
}

}  // namespace

std::size_t GradeReport::firstFailing() const {
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!cases[i].passed) {
      return i;
    }
  }
  return cases.size();
}

std::string_view outcomeName(GradeOutcome outcome) {
  switch (outcome) {
    case GradeOutcome::Passed: return "passed";
    case GradeOutcome::Failed: return "failed";
    case GradeOutcome::Refused: return "refused";
    case GradeOutcome::CompileError: return "compile-error";
    case GradeOutcome::TimedOut: return "timed-out";
    case GradeOutcome::Error: break;
  }
  return "error";
}

std::string gradeReportToJson(const GradeReport& report, const Exercise& exercise) {
  json cases = json::array();
  for (const CaseResult& c : report.cases) {
    json j = {{"name", c.name},
              {"passed", c.passed},
              {"pixels", c.pixels},
              {"share_within", c.shareWithin},
              {"worst", c.worst}};
    if (!c.hint.empty()) {
      j["hint"] = c.hint;
    }
    cases.push_back(std::move(j));
  }
  json out = {{"exercise", exercise.id},
              {"outcome", outcomeName(report.outcome)},
              {"passed", report.passed()},
              {"message", report.message},
              {"timed_out", report.timedOut},
              {"cases", cases},
              {"problems", problemsJson(report.problems)}};
  if (!report.compileLog.empty()) {
    out["compile_log"] = report.compileLog;
  }
  return out.dump(2) + "\n";
}

std::optional<GradeReport> gradeReportFromJson(std::string_view text) {
  try {
    const json j = json::parse(text.begin(), text.end());
    GradeReport r;
    const std::string outcome = j.at("outcome").get<std::string>();
    bool known = false;
    for (const GradeOutcome o : kOutcomes) {
      if (outcomeName(o) == outcome) {
        r.outcome = o;
        known = true;
      }
    }
    if (!known) {
      return std::nullopt;
    }
    r.message = j.at("message").get<std::string>();
    r.timedOut = j.at("timed_out").get<bool>();
    for (const json& c : j.at("cases")) {
      CaseResult result;
      result.name = c.at("name").get<std::string>();
      result.passed = c.at("passed").get<bool>();
      result.pixels = c.at("pixels").get<std::size_t>();
      result.shareWithin = c.at("share_within").get<double>();
      result.worst = c.at("worst").get<int>();
      result.hint = c.value("hint", std::string());
      r.cases.push_back(std::move(result));
    }
    for (const json& p : j.at("problems")) {
      r.problems.push_back({p.at("line").get<int>(), p.at("message").get<std::string>()});
    }
    r.compileLog = j.value("compile_log", std::string());
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

GradeReport gradeExerciseInProcess(const Exercise& exercise, std::string_view studentCode,
                                   const GradeOptions& options) {
  std::vector<StudentCodeProblem> problems = checkStudentCode(studentCode, exercise.seam());
  if (!problems.empty()) {
    return refusedReport(std::move(problems), options);
  }
  std::string error;
  const std::unique_ptr<HeadlessContext> context = HeadlessContext::create(&error);
  if (!context) {
    return errorReport("no GL context to grade with: " + error);
  }
  return gradeWithContext(exercise, studentCode, options);
}

GradeReport gradeExercise(const Exercise& exercise, std::string_view studentCode, const GradeOptions& options) {
  // Refused code never reaches a child, let alone a compiler.
  std::vector<StudentCodeProblem> problems = checkStudentCode(studentCode, exercise.seam());
  if (!problems.empty()) {
    return refusedReport(std::move(problems), options);
  }
  int fds[2];
  if (pipe(fds) != 0) {
    return errorReport(std::string("cannot make a pipe for the grading process: ") + std::strerror(errno));
  }
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return errorReport(std::string("cannot start the grading process: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // The child: dies with its parent, renders, reports, and leaves without
    // running the parent's exit handlers.
    close(fds[0]);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    const std::string text = gradeReportToJson(gradeExerciseInProcess(exercise, studentCode, options), exercise);
    std::size_t written = 0;
    while (written < text.size()) {
      const ssize_t n = write(fds[1], text.data() + written, text.size() - written);
      if (n < 0 && errno == EINTR) {
        continue;
      }
      if (n <= 0) {
        _exit(3);
      }
      written += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  const auto limit = std::chrono::duration<double>(options.timeLimitSeconds);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(limit);
  std::string text;
  const bool finished = readUntilClosed(fds[0], deadline, text);
  close(fds[0]);
  if (!finished) {
    kill(pid, SIGKILL);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!finished) {
    GradeReport r;
    r.outcome = GradeOutcome::TimedOut;
    r.timedOut = true;
    r.message = "did not finish within " + seconds(options.timeLimitSeconds) + " s: is there a loop that never ends?";
    return r;
  }
  if (WIFSIGNALED(status)) {
    return errorReport("the grading process ended with signal " + std::to_string(WTERMSIG(status)) +
                       " (a crash in the GL driver?)");
  }
  std::optional<GradeReport> report = gradeReportFromJson(text);
  if (!report) {
    return errorReport("the grading process ended without a report (exit status " +
                       std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  return *report;
}

}  // namespace lightlab
