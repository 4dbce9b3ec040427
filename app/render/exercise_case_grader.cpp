#include "render/exercise_case_grader.hpp"

#include "render/exercise_program.hpp"
#include "render/offscreen_render.hpp"

#include "lightlab/image_comparison.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

namespace lightlab {

namespace {

std::string caseLabel(std::size_t index, const std::string& name) {
  return "case " + std::to_string(index + 1) + ", \"" + name + "\"";
}

}  // namespace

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

namespace {

// |a - b| × 8 per colour channel, opaque: the exercise view's difference.
RgbaImage differenceImage(const RgbaImage& a, const RgbaImage& b) {
  RgbaImage out = a;
  for (std::size_t i = 0; i < out.pixels.size(); ++i) {
    const int d = std::abs(static_cast<int>(a.pixels[i]) - static_cast<int>(b.pixels[i]));
    out.pixels[i] = (i % 4 == 3) ? std::uint8_t{255} : static_cast<std::uint8_t>(std::min(255, d * 8));
  }
  return out;
}

GradeReport compileErrorReport(const std::string& log, std::string_view fileName) {
  GradeReport r;
  r.outcome = GradeOutcome::CompileError;
  r.compileLog = log;
  r.problems = studentProblemsFromLog(log, fileName);
  r.message = r.problems.empty() ? "does not compile (the errors are outside your function: see the log)"
                                 : "does not compile: " + r.problems.front().describe(fileName);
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

}  // namespace

GradeReport refusedGradeReport(std::vector<StudentCodeProblem> problems, std::string_view studentFileName) {
  GradeReport r;
  r.outcome = GradeOutcome::Refused;
  r.message = "refused before compiling: " + problems.front().describe(studentFileName);
  r.problems = std::move(problems);
  return r;
}

ExerciseCaseGrader::ExerciseCaseGrader(const Exercise& exercise, std::string_view code, const ShaderFileSource& shipped,
                                       Options options, SceneRenderer* reference)
    : m_exercise(exercise), m_options(std::move(options)), m_reference(reference) {
  std::vector<StudentCodeProblem> problems = checkStudentCode(code, m_exercise);
  if (!problems.empty()) {
    stop(refusedGradeReport(std::move(problems), m_options.studentFileName));
    return;
  }
  std::string error;
  if (!m_reference) {
    m_ownReference = SceneRenderer::create(shipped, &error);
    if (!m_ownReference) {
      stop(errorReport("the shipped shaders do not build: " + error));
      return;
    }
    m_reference = m_ownReference.get();
  }
  const std::optional<ShaderFileSource> source =
      exerciseShaderSource(shipped, m_exercise.seam(), code, m_options.studentFileName, &error);
  if (!source) {
    stop(errorReport(error));
    return;
  }
  m_student = SceneRenderer::create(*source, &error);
  if (!m_student) {
    stop(compileErrorReport(error, m_options.studentFileName));
  }
}

ExerciseCaseGrader::~ExerciseCaseGrader() = default;

void ExerciseCaseGrader::stop(GradeReport report) {
  m_report = std::move(report);
  m_done = true;
}

void ExerciseCaseGrader::gradeNext() {
  if (m_done) {
    return;
  }
  const std::size_t i = m_report.cases.size();
  const ExerciseCase& c = m_exercise.cases[i];
  const int size = m_options.size;
  std::string error;
  RenderReport drawn;
  const auto coverage =
      renderOffscreen(*m_reference, coverageScene(c.scene), m_meshes, {}, size, size, {}, &drawn, &error);
  if (!coverage || !drawn.problems.empty()) {
    stop(errorReport(caseLabel(i, c.name) + ": " + (coverage ? joined(drawn.problems) : error)));
    return;
  }
  const auto expected = renderOffscreen(*m_reference, c.scene, m_meshes, {}, size, size, {}, &drawn, &error);
  if (!expected || !drawn.problems.empty()) {
    stop(errorReport(caseLabel(i, c.name) + ": " + (expected ? joined(drawn.problems) : error)));
    return;
  }
  const auto actual = renderOffscreen(*m_student, c.scene, m_meshes, {}, size, size, {}, &drawn, &error);
  if (!actual) {
    stop(errorReport(caseLabel(i, c.name) + ": " + error));
    return;
  }
  if (!drawn.problems.empty()) {
    stop(compileErrorReport(joined(drawn.problems), m_options.studentFileName));
    return;
  }
  const std::vector<std::uint8_t> mask = interiorMask(*coverage, kGradeSilhouetteMargin);
  const ImageComparison cmp = compareImages(expected->pixels, actual->pixels, size, size, kImageTolerance, mask);
  if (cmp.pixels == 0) {
    stop(errorReport(caseLabel(i, c.name) + ": its scene shows no object to compare (the exercise needs fixing)"));
    return;
  }
  CaseResult result;
  result.name = c.name;
  result.passed = cmp.allWithin();
  result.pixels = cmp.pixels;
  result.shareWithin = cmp.shareWithin();
  result.worst = cmp.worst;
  result.maxPoints = c.points;
  if (!result.passed) {
    result.hint = c.hint;
    if (m_options.keepFailingImages && m_images.empty()) {
      m_images.push_back({i, *actual, *expected, differenceImage(*actual, *expected)});
    }
  }
  m_report.cases.push_back(std::move(result));
  if (m_report.cases.size() == m_exercise.cases.size()) {
    finish();
  }
}

const GradeReport& ExerciseCaseGrader::gradeAll() {
  while (!m_done) {
    gradeNext();
  }
  return m_report;
}

void ExerciseCaseGrader::finish() {
  m_done = true;
  const std::size_t failing = m_report.firstFailing();
  if (failing == m_report.cases.size()) {
    m_report.outcome = GradeOutcome::Passed;
    m_report.message = "passed all " + std::to_string(m_report.cases.size()) + " cases";
  } else {
    m_report.outcome = GradeOutcome::Failed;
    m_report.message = m_report.cases[failing].hint + " (" + caseLabel(failing, m_report.cases[failing].name) + ")";
  }
}

}  // namespace lightlab
