// File ▸ Export animation…'s choices as the command line's specs, the
// script's form of them, and the default file name (no window, no GL).
#include "viewer/animation_export.hpp"

#include "ui/animation_export_panel.hpp"

#include "lightlab/animation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <variant>

namespace lightlab {
namespace {

namespace fs = std::filesystem;
using Parameter = AnimationExportUi::Parameter;

AnimationExportUi choices(Parameter p, float from, float to, bool log) {
  AnimationExportUi ui;
  ui.parameter = p;
  ui.from = from;
  ui.to = to;
  ui.logSteps = log;
  return ui;
}

TEST(AnimationExportChoices, ShininessIsTheSelectedObjectsWithLogSteps) {
  const AnimationSpecs specs = animationSpecsFor(choices(Parameter::Shininess, 1, 1000, true), 2);
  ASSERT_EQ(specs.animate.size(), 1u);
  EXPECT_EQ(specs.animate[0], "objects[2].material.shininess=1..1000:log");
  EXPECT_TRUE(specs.orbit.empty());
}

TEST(AnimationExportChoices, SpecularAnimatesAllThreeChannels) {
  const AnimationSpecs specs = animationSpecsFor(choices(Parameter::Specular, 1, 0, false), 0);
  ASSERT_EQ(specs.animate.size(), 3u);
  EXPECT_EQ(specs.animate[0], "objects[0].material.ks[0]=1..0");
  EXPECT_EQ(specs.animate[2], "objects[0].material.ks[2]=1..0");
}

TEST(AnimationExportChoices, AttenuationAndOrbitsNameTheChosenLight) {
  AnimationExportUi ui = choices(Parameter::AttenuationC, 0, 0.5f, false);
  ui.light = 1;
  EXPECT_EQ(animationSpecsFor(ui, 0).animate.at(0), "lights[1].attenuation[2]=0..0.5");
  ui.parameter = Parameter::LightOrbit;
  EXPECT_EQ(animationSpecsFor(ui, 0).orbit.at(0), "light:1");
  ui.parameter = Parameter::CameraOrbit;
  EXPECT_EQ(animationSpecsFor(ui, 0).orbit.at(0), "camera");
}

TEST(AnimationExportChoices, EveryParameterGivesSpecsTheCommandLineParses) {
  for (int p = 0; p <= static_cast<int>(Parameter::KeyPath); ++p) {
    AnimationExportUi ui = choices(static_cast<Parameter>(p), 1, 100, true);
    ui.keyPath = "camera.fovy_deg";
    const AnimationSpecs specs = animationSpecsFor(ui, 0);
    for (const std::string& a : specs.animate) {
      EXPECT_TRUE(std::holds_alternative<AnimatedParameter>(parseAnimateSpec(a))) << a;
    }
    for (const std::string& o : specs.orbit) {
      EXPECT_TRUE(parseOrbitSpec(o).has_value()) << o;
    }
  }
}

TEST(AnimationExportChoices, DefaultsStartAtTheCurrentValue) {
  Scene scene;
  scene.objects.resize(1);
  scene.objects[0].material.shininess = 10.0f;
  AnimationExportUi ui;
  ui.parameter = Parameter::Shininess;
  setAnimationDefaults(ui, scene, 0);
  EXPECT_EQ(ui.from, 10.0f);
  EXPECT_EQ(ui.to, 1000.0f);
  EXPECT_TRUE(ui.logSteps);
  scene.objects[0].material.shininess = 5000.0f;
  setAnimationDefaults(ui, scene, 0);
  EXPECT_EQ(ui.to, 1.0f);  // already past 1000: towards the broad end
}

TEST(AnimationExportScript, ReadsSpecFramesFpsOutputAndSize) {
  auto parsed = animationExportUiFromScript("objects[0].material.shininess=1..1000:log 6 10 out/a.gif 160x120");
  ASSERT_TRUE(std::holds_alternative<AnimationExportUi>(parsed)) << std::get<std::string>(parsed);
  const auto& ui = std::get<AnimationExportUi>(parsed);
  EXPECT_EQ(ui.parameter, Parameter::KeyPath);
  EXPECT_EQ(ui.keyPath, "objects[0].material.shininess");
  EXPECT_TRUE(ui.logSteps);
  EXPECT_EQ(ui.frames, 6);
  EXPECT_EQ(ui.fps, 10);
  EXPECT_EQ(ui.format, AnimationExportUi::Format::Gif);
  EXPECT_TRUE(ui.customSize);
  EXPECT_EQ(ui.width, 160);
  EXPECT_EQ(ui.height, 120);
  auto orbit = animationExportUiFromScript("light:1 30 30 frames/");
  ASSERT_TRUE(std::holds_alternative<AnimationExportUi>(orbit));
  EXPECT_EQ(std::get<AnimationExportUi>(orbit).parameter, Parameter::LightOrbit);
  EXPECT_EQ(std::get<AnimationExportUi>(orbit).format, AnimationExportUi::Format::PngFrames);
}

TEST(AnimationExportScript, RefusesWhatTheCommandLineRefuses) {
  EXPECT_TRUE(std::holds_alternative<std::string>(animationExportUiFromScript("shininess 6 10 a.gif")));
  EXPECT_TRUE(std::holds_alternative<std::string>(animationExportUiFromScript("a=1..2 6 10 a.avi")));
  EXPECT_TRUE(std::holds_alternative<std::string>(animationExportUiFromScript("a=0..2:log 6 10 a.gif")));
  EXPECT_TRUE(std::holds_alternative<std::string>(animationExportUiFromScript("a=1..2 6 10 a.gif big")));
}

TEST(AnimationExportPath, NeverNamesAnExistingFile) {
  const fs::path folder =
      fs::temp_directory_path() /
      ("lightlab-export-path-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(folder);
  const auto when = std::chrono::system_clock::now();
  const fs::path first = newAnimationPath(folder, ".mp4", when);
  EXPECT_EQ(first.extension(), ".mp4");
  EXPECT_TRUE(first.filename().string().starts_with("lightlab-"));
  std::ofstream(first) << "x";
  const fs::path second = newAnimationPath(folder, ".mp4", when);
  EXPECT_EQ(second.stem().string(), first.stem().string() + "-2");
  fs::remove_all(folder);
}

}  // namespace
}  // namespace lightlab
