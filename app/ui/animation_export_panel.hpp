#pragma once

#include "lightlab/scene.hpp"

#include <string>
#include <vector>

namespace lightlab {

struct UiActions;

/// File ▸ Export animation…'s choices and what the viewer reports back
/// (plain data: the viewer turns it into an AnimationPlan with the core
/// parsers and runs the job; see viewer/animation_export.hpp).
struct AnimationExportUi {
  enum class Parameter {
    Shininess,
    Specular,
    LightOrbit,
    CameraOrbit,
    AttenuationA,
    AttenuationB,
    AttenuationC,
    KeyPath
  };
  enum class Format { Mp4, WebM, Gif, PngFrames };

  bool open = false;
  Parameter parameter = Parameter::Shininess;
  int light = 0;        ///< for LightOrbit and the attenuations
  std::string keyPath;  ///< for KeyPath
  float from = 1.0f;
  float to = 1000.0f;
  bool logSteps = true;  ///< α steps in equal ratios by default
  int frames = 60;
  int fps = 30;
  bool customSize = false;  ///< else the view's size
  int width = 1280;
  int height = 720;
  Format format = Format::Mp4;
  bool labels = true;
  std::string output;  ///< empty: lightlab-DATE-TIME.EXT in the screenshot folder

  // Filled in by the viewer each frame.
  std::string error;  ///< why the last Export did not start (key path and expectation)
  bool running = false;
  float progress = 0.0f;  ///< 0..1
  std::string status;     ///< "Frame 12 of 60", "Encoding…"
};

/// The `--animate` specs ("KEY=FROM..TO[:log]") and `--orbit` specs
/// ("light:K", "camera") the choices mean, for the core's parsers. k_s
/// animates its three channels together.
struct AnimationSpecs {
  std::vector<std::string> animate;
  std::vector<std::string> orbit;
};
AnimationSpecs animationSpecsFor(const AnimationExportUi& ui, int selectedObject);

/// Sets FROM and TO for the chosen parameter: FROM its current value in
/// `scene`, TO the other end of its range.
void setAnimationDefaults(AnimationExportUi& ui, const Scene& scene, int selectedObject);

/// The window (when ui.open). Export sets actions.startAnimationExport,
/// Cancel actions.cancelAnimationExport.
void animationExportWindow(const Scene& scene, int selectedObject, AnimationExportUi& ui, UiActions& actions);

}  // namespace lightlab
