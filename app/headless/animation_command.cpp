#include "headless/animation_command.hpp"

#include "headless/still_renderer.hpp"
#include "scene_input.hpp"
#include "video/animation_writer.hpp"

#include "lightlab/animation.hpp"
#include "lightlab/scene_json.hpp"

#include <csignal>
#include <iostream>
#include <variant>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

// Set by SIGINT/SIGTERM so an interrupted export cancels (its temporary
// removed) instead of dying with it on disk. A signal handler can reach
// nothing but a flag of this kind, hence the one file-scope variable.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void onInterrupt(int) {
  g_interrupted = 1;
}

}  // namespace

int runAnimationCommand(const RenderCommand& cmd) {
  // ---- usage (exit 2) -----------------------------------------------------
  if (cmd.animate.empty() && cmd.orbit.empty()) {
    std::cerr << "lightlab render: --frames and --fps need --animate or --orbit\n";
    return 2;
  }
  if (cmd.inputs.size() != 1) {
    std::cerr << "lightlab render: an animation is made from one scene, not " << cmd.inputs.size() << "\n";
    return 2;
  }
  if (!cmd.sweep.empty()) {
    std::cerr << "lightlab render: --sweep makes separate images; use --animate for an animation, not both\n";
    return 2;
  }
  std::vector<SceneOverride> sets;
  for (const std::string& s : cmd.sets) {
    auto o = parseOverride(s);
    if (!o) {
      std::cerr << "lightlab render: --set '" << s << "': expected key.path=value\n";
      return 2;
    }
    sets.push_back(*o);
  }
  AnimationPlan plan;
  int badValues = 0;
  for (const std::string& a : cmd.animate) {
    auto parsed = parseAnimateSpec(a);
    if (const auto* e = std::get_if<AnimateSpecError>(&parsed)) {
      std::cerr << "lightlab render: --animate '" << a << "': " << (e->keyPath.empty() ? "" : e->keyPath + ": ")
                << e->message << "\n";
      if (!e->badValue) {
        return 2;
      }
      ++badValues;
      continue;
    }
    plan.parameters.push_back(std::get<AnimatedParameter>(parsed));
  }
  for (const std::string& o : cmd.orbit) {
    auto parsed = parseOrbitSpec(o);
    if (!parsed) {
      std::cerr << "lightlab render: --orbit '" << o << "': expected light:K (K = 0, 1, ...) or camera\n";
      return 2;
    }
    plan.orbits.push_back(*parsed);
  }

  // ---- values (exit 1, nothing written) -----------------------------------
  const int frames = cmd.frames.value_or(kDefaultAnimationFrames);
  plan.frames = frames;
  const int fps = cmd.fps.value_or(kDefaultAnimationFps);
  if (frames < 1 || frames > kMaxAnimationFrames) {
    std::cerr << "lightlab render: --frames " << frames << ": must be 1 to " << kMaxAnimationFrames << "\n";
    ++badValues;
  }
  if (fps < 1 || fps > kMaxAnimationFps) {
    std::cerr << "lightlab render: --fps " << fps << ": must be 1 to " << kMaxAnimationFps << "\n";
    ++badValues;
  }
  const fs::path out(cmd.output);
  const std::optional<AnimationFormat> format = animationFormatFor(out);
  if (!format) {
    std::cerr << "lightlab render: -o " << cmd.output
              << ": an animation is written as .mp4, .webm, .gif or a folder of PNG frames (ending in '/')\n";
    ++badValues;
  }
  std::error_code ec;
  if (format == AnimationFormat::PngFolder && !fs::is_directory(out, ec)) {
    std::cerr << "lightlab render: output folder '" << cmd.output << "' does not exist\n";
    ++badValues;
  }
  if (badValues > 0) {
    return 1;
  }

  // Frame i's scene: the file with --set, then each animated value and
  // orbit position as one more override, so every frame is validated by the
  // scene rules (parameters' limits, key names) with its key path named,
  // and its PNG chunk or a still from `--set` of the same text is the same scene.
  const fs::path input(cmd.inputs.front());
  const SceneParseResult base = loadSceneInput(input, sets);
  if (!base.ok()) {
    std::cerr << base.describe() << "\n";
    return 1;
  }
  const Scene& scene = *base.scene;
  MeshLibrary bounds;
  const glm::vec3 centre = bounds.sceneBounds(scene, input.parent_path()).centre();
  if (const std::optional<int> k = orbitLightMissing(plan, scene)) {
    std::cerr << input.string() << ": lights[" << *k << "]: --orbit light:" << *k << ": no such light (the scene has "
              << scene.lights.size() << ")\n";
    return 1;
  }
  std::vector<std::vector<SceneOverride>> frameOverrides(frames, sets);
  for (int i = 0; i < frames; ++i) {
    for (SceneOverride& o : animationFrameOverrides(plan, scene, centre, i)) {
      frameOverrides[i].push_back(std::move(o));
    }
  }
  std::vector<Scene> frameScenes;
  frameScenes.reserve(frames);
  for (int i = 0; i < frames; ++i) {
    const SceneParseResult parsed = loadSceneInput(input, frameOverrides[i]);
    if (!parsed.ok()) {
      // The first frame that fails says why; later ones would repeat it.
      std::cerr << parsed.describe() << "\n";
      std::cerr << "lightlab render: frame " << i << " of " << frames << " is not a valid scene; nothing written\n";
      return 1;
    }
    frameScenes.push_back(*parsed.scene);
  }

  // ---- render and write ---------------------------------------------------
  std::string error;
  auto renderer = StillRenderer::create({cmd.labels, cmd.lightMarkers, cmd.verbose}, &error);
  if (!renderer) {
    std::cerr << "lightlab render: " << error << "\n";
    return 1;
  }
  AnimationSettings settings;
  settings.output = out;
  settings.format = *format;
  settings.width = cmd.width;
  settings.height = cmd.height;
  settings.fps = fps;
  settings.frameStem =
      input.string().starts_with(kBuiltinPrefix) ? input.string().substr(kBuiltinPrefix.size()) : input.stem().string();
  // The handler goes in before the writer makes its temporary file: a
  // Ctrl+C between the two would otherwise kill the process with the file
  // on disk (seen under the sanitizers' slower start).
  g_interrupted = 0;
  auto previousInt = std::signal(SIGINT, onInterrupt);
  auto previousTerm = std::signal(SIGTERM, onInterrupt);
  std::unique_ptr<AnimationWriter> writer = openAnimationWriter(settings, &error);
  if (!writer) {
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
    std::cerr << error << "\n";
    return 1;
  }
  int status = 0;
  for (int i = 0; i < frames && status == 0; ++i) {
    if (g_interrupted) {
      break;
    }
    auto image = renderer->render(frameScenes[i], input.parent_path(), cmd.width, cmd.height, input.string(), &error);
    if (!image) {
      std::cerr << error << "\n";
      status = 1;
      break;
    }
    if (auto problem = writer->addFrame(*image, sceneToJson(frameScenes[i]))) {
      std::cerr << *problem << "\n";
      status = 1;
    }
    if (cmd.verbose) {
      std::cerr << "lightlab render: frame " << i + 1 << " of " << frames << "\n";
    }
  }
  if (status == 0 && g_interrupted) {
    std::cerr << "lightlab render: interrupted; nothing written\n";
    status = 1;
  }
  if (status == 0) {
    if (auto problem = writer->finish()) {
      std::cerr << *problem << "\n";
      status = 1;
    }
  }
  writer.reset();  // without finish(): cancelled, its temporary removed
  std::signal(SIGINT, previousInt);
  std::signal(SIGTERM, previousTerm);
  if (status == 0) {
    std::cout << out.string() << "\n";
  }
  return status;
}

}  // namespace lightlab
