#pragma once

#include "ui/animation_export_panel.hpp"

#include "lightlab/animation.hpp"
#include "lightlab/scene.hpp"

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace lightlab {

class MeshLibrary;
class SceneRenderer;

/// File ▸ Export animation…'s job (no ImGui): the plan built from the
/// window's choices with the same parsers as `lightlab render --animate`,
/// every frame's scene validated before anything is written, then frames
/// rendered offscreen a few per UI frame (time-boxed, so the window stays
/// responsive) into an AnimationWriter. A failure or Cancel removes the
/// temporary (the writer does); nothing appears under the output before
/// the end. GIF's finish() encodes every frame at once: it runs on the UI
/// thread in the frame after the last one was added, while the window says
/// "Encoding…".
///
/// An interface because the browser build has no FFmpeg: the desktop's
/// entry point (run_viewer.cpp) hands the viewer makeAnimationExport();
/// the browser's hands it nothing and the menu leaves the item out.
class AnimationExport {
 public:
  /// How the job ended: `path` is set when the file (or folder) is in place.
  struct Outcome {
    std::optional<std::filesystem::path> path;
    std::string message;  ///< why nothing was written, when path is empty
  };
  /// What the export is made from.
  struct Context {
    const Scene& scene;
    const std::filesystem::path& base;  ///< relative glTF paths
    int selectedObject = 0;
    MeshLibrary& meshes;
    std::filesystem::path folder;  ///< the screenshot folder, for a default name
    int viewWidth = 0;             ///< the view's size, unless the window asks for another
    int viewHeight = 0;
  };

  virtual ~AnimationExport() = default;

  /// Builds the plan from `ui`, validates every frame and opens the
  /// writer. nullopt when it started, else why not (a key path and what was
  /// expected, e.g. "frame 3: objects[0].material.shininess: ... at most 10000");
  /// then nothing was written.
  virtual std::optional<std::string> start(const AnimationExportUi& ui, const Context& context) = 0;
  /// `export-animation SPEC FRAMES FPS OUT [WxH]` of a script (script.hpp):
  /// puts the choices into `ui` (so the window shows them) and start()s.
  virtual std::optional<std::string> startFromScript(std::string_view argument, AnimationExportUi& ui,
                                                     const Context& context) = 0;

  virtual bool running() const = 0;
  /// Renders frames for about `budget` (at least one), or finishes. Needs
  /// the GL context current; leaves an offscreen framebuffer bound (the
  /// caller binds the window's again). Returns the outcome once it ended.
  virtual std::optional<Outcome> step(SceneRenderer& renderer, MeshLibrary& meshes,
                                      std::chrono::milliseconds budget) = 0;
  /// Stops at the next step(), which removes what was written.
  virtual void cancel() = 0;

  /// For the window: 0..1 and "Frame 12 of 60" / "Encoding…".
  virtual float progress() const = 0;
  virtual std::string status() const = 0;
};

/// The desktop's export (FFmpeg through app/video).
std::unique_ptr<AnimationExport> makeAnimationExport();

/// A new name in `folder` that overwrites nothing: lightlab-YYYYMMDD-HHMMSS.EXT
/// (then -2, -3, ...); `extension` empty names a folder for PNG frames.
std::filesystem::path newAnimationPath(const std::filesystem::path& folder, std::string_view extension,
                                       std::chrono::system_clock::time_point when);

/// The choices `export-animation SPEC FRAMES FPS OUT [WxH]` means: SPEC is
/// KEY=FROM..TO[:log], light:K or camera; OUT's extension chooses the
/// format (a name ending in '/' is PNG frames). Or why the text is not of
/// that form.
std::variant<AnimationExportUi, std::string> animationExportUiFromScript(std::string_view argument);

}  // namespace lightlab
