#include "headless/render_command.hpp"

#include "headless/animation_command.hpp"
#include "headless/handout.hpp"
#include "headless/still_renderer.hpp"
#include "image/png_file.hpp"
#include "scene_input.hpp"

#include "lightlab/scene_json.hpp"
#include "lightlab/translation.hpp"

#include <filesystem>
#include <iostream>
#include <optional>

namespace lightlab {

namespace fs = std::filesystem;

std::vector<std::string> splitSweepValues(const std::string& list) {
  std::vector<std::string> values;
  std::string current;
  int depth = 0;
  bool quoted = false;
  for (char c : list) {
    if (c == '"') {
      quoted = !quoted;
    } else if (!quoted && (c == '[' || c == '{')) {
      ++depth;
    } else if (!quoted && (c == ']' || c == '}')) {
      --depth;
    } else if (!quoted && depth == 0 && c == ',') {
      values.push_back(current);
      current.clear();
      continue;
    }
    current += c;
  }
  values.push_back(current);
  return values;
}

namespace {

// A sweep value as a file-name part: "128" stays, "[1,0,0]" becomes "1_0_0".
std::string fileNamePart(const std::string& value) {
  std::string out;
  for (char c : value) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') {
      out += c;
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_')
    out.pop_back();
  while (!out.empty() && out.front() == '_')
    out.erase(out.begin());
  return out.empty() ? "value" : out;
}

std::string lastKey(const std::string& keyPath) {
  const std::size_t dot = keyPath.find_last_of('.');
  std::string key = dot == std::string::npos ? keyPath : keyPath.substr(dot + 1);
  const std::size_t bracket = key.find('[');
  return bracket == std::string::npos ? key : key.substr(0, bracket);
}

struct Job {
  fs::path input;
  std::vector<SceneOverride> overrides;
  fs::path output;
};

// --lang: the shipped catalogs registered, and the one asked for in use
// ("es_ES" and "zh" as the viewer reads LANGUAGE); false with a message
// when none matches.
bool useHandoutLanguage(const std::string& asked) {
  for (const std::string& problem : i18n::useShippedLanguages()) {
    std::cerr << "lightlab render: " << problem << "\n";
  }
  const std::string wanted[] = {asked};
  const std::string code = asked == "pseudo" ? asked : i18n::chooseLanguage(wanted);
  const bool english = asked == "en" || asked.starts_with("en_") || asked.starts_with("en-");
  if ((code == "en" && !english) || !i18n::useLanguage(code)) {
    std::string codes;
    for (const i18n::Language& l : i18n::languages()) {
      codes += (codes.empty() ? "" : ", ") + l.code;
    }
    std::cerr << "lightlab render: --lang " << asked << ": expected one of " << codes << "\n";
    return false;
  }
  return true;
}

// A lesson renders as a handout (headless/handout.hpp), alone and into a folder.
int renderLesson(const RenderCommand& cmd, const std::string& input, LessonParseResult lesson) {
  if (cmd.inputs.size() > 1 || !cmd.sets.empty() || !cmd.sweep.empty() || !cmd.animate.empty() || !cmd.orbit.empty()) {
    std::cerr << "lightlab render: " << input
              << " is a lesson: it renders alone, as a handout (-o FOLDER/), without --set, --sweep, --animate "
                 "or --orbit\n";
    return 2;
  }
  if (!lesson.ok()) {
    std::cerr << lesson.describe() << "\n";
    return 1;
  }
  const fs::path out(cmd.output);
  std::error_code ec;
  if (out.extension() == ".png" && !fs::is_directory(out, ec)) {
    std::cerr << "lightlab render: -o " << cmd.output << ": a lesson's handout is a folder (-o "
              << out.parent_path().append(out.stem().string()).string() << "/)\n";
    return 2;
  }
  HandoutRequest request;
  request.lesson = std::move(*lesson.lesson);
  request.source = input;
  request.sceneFolder = input.starts_with(kBuiltinPrefix) ? fs::current_path(ec) : fs::path(input).parent_path();
  request.output = out;
  request.width = cmd.width;
  request.height = cmd.height;
  request.lightMarkers = cmd.lightMarkers;
  request.verbose = cmd.verbose;
  return writeHandout(request);
}

}  // namespace

int runRenderCommand(const RenderCommand& cmd) {
  if (cmd.width < 1 || cmd.height < 1 || cmd.width > kMaxRenderSize || cmd.height > kMaxRenderSize) {
    std::cerr << "lightlab render: --width and --height must be 1 to " << kMaxRenderSize << "\n";
    return 2;
  }
  if (!cmd.language.empty() && !useHandoutLanguage(cmd.language)) {
    return 2;
  }
  const bool animation = !cmd.animate.empty() || !cmd.orbit.empty() || cmd.frames || cmd.fps;
  for (const std::string& input : cmd.inputs) {
    if (auto lesson = loadLessonInput(input)) {
      if (animation) {
        std::cerr << "lightlab render: " << input
                  << " is a lesson, which renders as handouts; --animate and --orbit need a scene\n";
        return 2;
      }
      return renderLesson(cmd, input, std::move(*lesson));
    }
  }
  if (animation) {
    return runAnimationCommand(cmd);
  }
  std::vector<SceneOverride> overrides;
  for (const std::string& s : cmd.sets) {
    auto o = parseOverride(s);
    if (!o) {
      std::cerr << "lightlab render: --set '" << s << "': expected key.path=value\n";
      return 2;
    }
    overrides.push_back(*o);
  }
  std::optional<SceneOverride> sweep;
  std::vector<std::string> sweepValues;
  if (!cmd.sweep.empty()) {
    sweep = parseOverride(cmd.sweep);
    if (!sweep || sweep->value.empty()) {
      std::cerr << "lightlab render: --sweep '" << cmd.sweep << "': expected key.path=v1,v2,...\n";
      return 2;
    }
    sweepValues = splitSweepValues(sweep->value);
  }

  // Output: one file for one image; otherwise (or when it names a folder) a folder.
  const fs::path out(cmd.output);
  std::error_code ec;
  const bool outputIsFolder = fs::is_directory(out, ec) || cmd.output.ends_with('/');
  const std::size_t imageCount = cmd.inputs.size() * std::max<std::size_t>(1, sweepValues.size());
  if (!outputIsFolder && cmd.inputs.size() > 1) {
    std::cerr << "lightlab render: " << cmd.inputs.size() << " scenes need an output folder: -o " << cmd.output
              << "/\n";
    return 2;
  }
  if (outputIsFolder && !fs::is_directory(out, ec)) {
    std::cerr << "lightlab render: output folder '" << cmd.output << "' does not exist\n";
    return 1;
  }
  if (!outputIsFolder && out.extension() != ".png") {
    std::cerr << "lightlab render: -o " << cmd.output << ": expected a .png file or a folder\n";
    return 2;
  }

  std::vector<Job> jobs;
  jobs.reserve(imageCount);
  for (const std::string& input : cmd.inputs) {
    const fs::path in(input);
    const std::string stem =
        input.starts_with(kBuiltinPrefix) ? input.substr(kBuiltinPrefix.size()) : in.stem().string();
    if (!sweep) {
      jobs.push_back({in, overrides, outputIsFolder ? out / (stem + ".png") : out});
      continue;
    }
    for (const std::string& value : sweepValues) {
      std::vector<SceneOverride> all = overrides;
      all.push_back({sweep->keyPath, value});
      const std::string suffix = "-" + lastKey(sweep->keyPath) + "-" + fileNamePart(value) + ".png";
      const fs::path target =
          outputIsFolder ? out / (stem + suffix) : out.parent_path() / (out.stem().string() + suffix);
      jobs.push_back({in, std::move(all), target});
    }
  }

  std::string error;
  auto renderer = StillRenderer::create({cmd.labels, cmd.lightMarkers, cmd.verbose}, &error);
  if (!renderer) {
    std::cerr << "lightlab render: " << error << "\n";
    return 1;
  }
  int failures = 0;
  for (const Job& job : jobs) {
    const SceneParseResult parsed = loadSceneInput(job.input, job.overrides);
    if (!parsed.ok()) {
      std::cerr << parsed.describe() << "\n";
      ++failures;
      continue;
    }
    const Scene& scene = *parsed.scene;
    auto image = renderer->render(scene, job.input.parent_path(), cmd.width, cmd.height, job.input.string(), &error);
    if (!image) {
      std::cerr << error << "\n";
      ++failures;
      continue;
    }
    if (auto problem = writePngAtomically(job.output, *image, sceneToJson(scene))) {
      std::cerr << *problem << "\n";
      ++failures;
      continue;
    }
    std::cout << job.output.string() << "\n";
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace lightlab
