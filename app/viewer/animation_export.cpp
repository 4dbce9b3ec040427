#include "viewer/animation_export.hpp"

#include "labels/label_painter.hpp"
#include "labels/view_labels.hpp"
#include "render/mesh_library.hpp"
#include "render/offscreen_render.hpp"
#include "video/animation_writer.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/scene_json.hpp"
#include "lightlab/translation.hpp"

#include <cstdio>
#include <ctime>
#include <sstream>

namespace lightlab {

namespace fs = std::filesystem;
using i18n::tr;

namespace {

// As many as `lightlab render --frames` takes (headless/render_command.hpp).
constexpr int kMaxExportFrames = 10000;

std::string_view extensionOf(AnimationExportUi::Format f) {
  switch (f) {
    case AnimationExportUi::Format::Mp4: return ".mp4";
    case AnimationExportUi::Format::WebM: return ".webm";
    case AnimationExportUi::Format::Gif: return ".gif";
    case AnimationExportUi::Format::PngFrames: return "";
  }
  return "";
}

std::string describe(const AnimateSpecError& e) {
  return (e.keyPath.empty() ? "" : e.keyPath + ": ") + e.message;
}

class AnimationExportJob final : public AnimationExport {
 public:
  AnimationExportJob() = default;
  ~AnimationExportJob() override;
  AnimationExportJob(const AnimationExportJob&) = delete;
  AnimationExportJob& operator=(const AnimationExportJob&) = delete;

  std::optional<std::string> start(const AnimationExportUi& ui, const Context& context) override;
  std::optional<std::string> startFromScript(std::string_view argument, AnimationExportUi& ui,
                                             const Context& context) override {
    auto parsed = animationExportUiFromScript(argument);
    if (const auto* problem = std::get_if<std::string>(&parsed)) {
      return *problem;
    }
    ui = std::get<AnimationExportUi>(std::move(parsed));
    ui.open = true;
    return start(ui, context);
  }
  bool running() const override { return m_writer != nullptr; }
  std::optional<Outcome> step(SceneRenderer& renderer, MeshLibrary& meshes, std::chrono::milliseconds budget) override;
  void cancel() override { m_cancelled = true; }
  float progress() const override;
  std::string status() const override;

 private:
  Outcome end(std::optional<fs::path> path, std::string message);

  std::unique_ptr<AnimationWriter> m_writer;
  std::unique_ptr<LabelPainter> m_painter;  // when the window asked for labels
  std::vector<Scene> m_frames;
  fs::path m_base;
  fs::path m_output;
  bool m_madeFolder = false;  // PNG frames: the folder was made for this export
  int m_width = 0;
  int m_height = 0;
  int m_next = 0;
  bool m_cancelled = false;
  bool m_encodingShown = false;  // one UI frame has said "Encoding…" before finish() blocks
};

}  // namespace

std::unique_ptr<AnimationExport> makeAnimationExport() {
  return std::make_unique<AnimationExportJob>();
}

AnimationExportJob::~AnimationExportJob() {
  if (m_writer) {
    m_writer->cancel();
    m_writer.reset();
    if (m_madeFolder) {
      std::error_code ec;
      fs::remove(m_output, ec);  // only if empty: what the writer left
    }
  }
}

fs::path newAnimationPath(const fs::path& folder, std::string_view extension,
                          std::chrono::system_clock::time_point when) {
  const std::time_t t = std::chrono::system_clock::to_time_t(when);
  std::tm local{};
  localtime_r(&t, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "lightlab-%Y%m%d-%H%M%S", &local);
  std::error_code ec;
  for (int n = 1;; ++n) {
    const std::string name = std::string(stamp) + (n == 1 ? "" : "-" + std::to_string(n)) + std::string(extension);
    fs::path candidate = folder / name;
    if (!fs::exists(candidate, ec)) {
      return candidate;
    }
  }
}

std::optional<std::string> AnimationExportJob::start(const AnimationExportUi& ui, const Context& context) {
  const Scene& scene = context.scene;
  const fs::path& base = context.base;
  const int selectedObject = context.selectedObject;
  if (running()) {
    return std::string(tr("an export is already running"));
  }
  // The plan, with the command line's parsers and limits.
  const AnimationSpecs specs = animationSpecsFor(ui, selectedObject);
  AnimationPlan plan;
  for (const std::string& a : specs.animate) {
    auto parsed = parseAnimateSpec(a);
    if (const auto* e = std::get_if<AnimateSpecError>(&parsed)) {
      return describe(*e);
    }
    plan.parameters.push_back(std::get<AnimatedParameter>(parsed));
  }
  for (const std::string& o : specs.orbit) {
    auto parsed = parseOrbitSpec(o);
    if (!parsed) {
      return formatted(tr("orbit '%s': expected light:K (K = 0, 1, ...) or camera"), o.c_str());
    }
    plan.orbits.push_back(*parsed);
  }
  if (ui.frames < 1 || ui.frames > kMaxExportFrames) {
    // TRANSLATORS: "Frames" is the Export animation window's field.
    return formatted(tr("Frames: %d: must be 1 to %d"), ui.frames, kMaxExportFrames);
  }
  if (ui.fps < 1 || ui.fps > kMaxAnimationFps) {
    // TRANSLATORS: "Frames per second" is the Export animation window's field.
    return formatted(tr("Frames per second: %d: must be 1 to %d"), ui.fps, kMaxAnimationFps);
  }
  plan.frames = ui.frames;
  if (const std::optional<int> k = orbitLightMissing(plan, scene)) {
    // TRANSLATORS: lights[%d] is a key path of the scene file; then how many lights the scene has.
    return formatted(tr("lights[%d]: no such light (the scene has %zu)"), *k, scene.lights.size());
  }

  // Every frame's scene, validated by the scene rules (the key path named)
  // before anything is written.
  const std::string json = sceneToJson(scene);
  const glm::vec3 centre = context.meshes.sceneBounds(scene, base).centre();
  std::vector<Scene> frames;
  frames.reserve(static_cast<std::size_t>(plan.frames));
  for (int i = 0; i < plan.frames; ++i) {
    const SceneParseResult parsed =
        parseScene(json, "frame " + std::to_string(i), animationFrameOverrides(plan, scene, centre, i));
    if (!parsed.ok()) {
      return formatted(tr("%s\nNothing was written."), parsed.describe().c_str());
    }
    frames.push_back(*parsed.scene);
  }

  AnimationSettings settings;
  settings.format = *animationFormatFor(
      extensionOf(ui.format).empty() ? fs::path("frames/") : fs::path("a").replace_extension(extensionOf(ui.format)));
  settings.width = ui.customSize ? ui.width : context.viewWidth;
  settings.height = ui.customSize ? ui.height : context.viewHeight;
  if (!ui.customSize && needsEvenSize(settings.format)) {
    settings.width &= ~1;  // the view's size, made even for H.264
    settings.height &= ~1;
  }
  settings.fps = ui.fps;
  settings.frameStem = "frame";
  fs::path output = ui.output.empty()
                        ? newAnimationPath(context.folder, extensionOf(ui.format), std::chrono::system_clock::now())
                        : fs::path(ui.output);
  std::error_code ec;
  m_madeFolder = false;
  if (settings.format == AnimationFormat::PngFolder) {
    if (!fs::is_directory(output, ec)) {
      if (!fs::create_directories(output, ec) || ec) {
        return ec ? formatted(tr("%s: cannot make the folder for PNG frames: %s"), output.c_str(), ec.message().c_str())
                  : formatted(tr("%s: cannot make the folder for PNG frames"), output.c_str());
      }
      m_madeFolder = true;
    }
  } else if (ui.output.empty()) {
    fs::create_directories(context.folder, ec);
  }
  settings.output = output;
  std::string error;
  m_writer = openAnimationWriter(settings, &error);
  if (!m_writer) {
    if (m_madeFolder) {
      fs::remove(output, ec);
    }
    return error;
  }
  m_painter.reset();
  if (ui.labels) {
    std::string fontError;
    if (auto painter = LabelPainter::load(labelFontPath(), &fontError)) {
      m_painter = std::make_unique<LabelPainter>(std::move(*painter));
    }
  }
  m_frames = std::move(frames);
  m_base = base;
  m_output = output;
  m_width = settings.width;
  m_height = settings.height;
  m_next = 0;
  m_cancelled = false;
  m_encodingShown = false;
  return std::nullopt;
}

AnimationExport::Outcome AnimationExportJob::end(std::optional<fs::path> path, std::string message) {
  if (!path && m_writer) {
    m_writer->cancel();
  }
  m_writer.reset();
  if (!path && m_madeFolder) {
    std::error_code ec;
    fs::remove(m_output, ec);  // only if empty: the writer took its frames back
  }
  m_frames.clear();
  m_painter.reset();
  return Outcome{std::move(path), std::move(message)};
}

std::optional<AnimationExport::Outcome> AnimationExportJob::step(SceneRenderer& renderer, MeshLibrary& meshes,
                                                                 std::chrono::milliseconds budget) {
  if (!m_writer) {
    return std::nullopt;
  }
  if (m_cancelled) {
    return end(std::nullopt, formatted(tr("Export cancelled; nothing written (%s)"), m_output.c_str()));
  }
  const int count = static_cast<int>(m_frames.size());
  if (m_next >= count) {
    if (!m_encodingShown) {
      m_encodingShown = true;  // this frame is presented with "Encoding…"; the next one finishes
      return std::nullopt;
    }
    if (auto problem = m_writer->finish()) {
      return end(std::nullopt, formatted(tr("Export failed; nothing written: %s"), problem->c_str()));
    }
    return end(m_output, "");
  }
  const auto started = std::chrono::steady_clock::now();
  do {
    const Scene& scene = m_frames[static_cast<std::size_t>(m_next)];
    RenderReport report;
    std::string error;
    auto image = renderOffscreen(renderer, scene, meshes, m_base, m_width, m_height, RenderOptions{}, &report, &error);
    if (!image) {
      return end(std::nullopt, formatted(tr("Export failed at frame %d; nothing written: %s"), m_next, error.c_str()));
    }
    if (m_painter) {
      const Viewport viewport{m_width, m_height};
      const Camera camera = effectiveCamera(scene, meshes, m_base, viewport.aspect());
      m_painter->paint(*image, exponentLabels(scene, camera, viewport), defaultLabelHeight(m_height));
    }
    if (auto problem = m_writer->addFrame(*image, sceneToJson(scene))) {
      return end(std::nullopt, formatted(tr("Export failed; nothing written: %s"), problem->c_str()));
    }
    ++m_next;
  } while (m_next < count && std::chrono::steady_clock::now() - started < budget);
  return std::nullopt;
}

float AnimationExportJob::progress() const {
  return m_frames.empty() ? 0.0f : static_cast<float>(m_next) / static_cast<float>(m_frames.size());
}

std::string AnimationExportJob::status() const {
  if (m_next >= static_cast<int>(m_frames.size())) {
    return tr("Encoding…");
  }
  return formatted(tr("Frame %d of %zu"), m_next + 1, m_frames.size());
}

std::variant<AnimationExportUi, std::string> animationExportUiFromScript(std::string_view argument) {
  std::istringstream in{std::string(argument)};
  std::string spec, out, size;
  AnimationExportUi ui;
  if (!(in >> spec >> ui.frames >> ui.fps >> out)) {
    return std::string("expected export-animation KEY=FROM..TO[:log] | light:K | camera FRAMES FPS OUT [WxH]");
  }
  if (in >> size) {
    if (std::sscanf(size.c_str(), "%dx%d", &ui.width, &ui.height) != 2) {
      return "size '" + size + "': expected WxH, e.g. 160x120";
    }
    ui.customSize = true;
  }
  if (auto orbit = parseOrbitSpec(spec)) {
    ui.parameter = orbit->camera ? AnimationExportUi::Parameter::CameraOrbit : AnimationExportUi::Parameter::LightOrbit;
    ui.light = orbit->light;
  } else {
    auto parsed = parseAnimateSpec(spec);
    if (const auto* e = std::get_if<AnimateSpecError>(&parsed)) {
      return describe(*e);
    }
    const auto& p = std::get<AnimatedParameter>(parsed);
    ui.parameter = AnimationExportUi::Parameter::KeyPath;
    ui.keyPath = p.keyPath;
    ui.from = static_cast<float>(p.from);
    ui.to = static_cast<float>(p.to);
    ui.logSteps = p.steps == AnimationSteps::Logarithmic;
  }
  const auto format = animationFormatFor(out);
  if (!format) {
    return "OUT '" + out + "': expected .mp4, .webm, .gif or a folder ending in '/'";
  }
  ui.format = *format == AnimationFormat::Mp4    ? AnimationExportUi::Format::Mp4
              : *format == AnimationFormat::WebM ? AnimationExportUi::Format::WebM
              : *format == AnimationFormat::Gif  ? AnimationExportUi::Format::Gif
                                                 : AnimationExportUi::Format::PngFrames;
  ui.output = out;
  return ui;
}

}  // namespace lightlab
