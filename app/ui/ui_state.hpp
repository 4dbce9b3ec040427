#pragma once

#include "ui/animation_export_panel.hpp"
#include "ui/commands.hpp"
#include "ui/lesson_ui.hpp"
#include "ui/presentation.hpp"
#include "ui/theme.hpp"
#include "ui/webgl_export_window.hpp"

#include "ui/teach_state.hpp"

#include "lightlab/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace lightlab {

struct ScreenshotSettings {
  bool withPanels = false;  ///< the whole window as shown (view size only)
  bool customSize = false;  ///< render offscreen at width×height instead of the view's size
  int width = 3840;
  int height = 2160;
  std::string folder;  ///< where screenshots go; edited in the panel
};

/// The glTF model of the selected object, for the Model file panel: the
/// viewer fills in path and notices each frame; the panel edits the
/// normal-generation choice, which the viewer applies to its MeshLibrary.
struct ModelFileUi {
  std::string path;                  ///< empty: the selected object is a built-in mesh
  std::vector<std::string> notices;  ///< the loader's ("normals were generated", ...)
  bool flatNormals = false;          ///< generated normals: flat, else smooth by the angle
  float smoothingAngleDeg = 60.0f;
};

/// What the platform offers that the menus show or leave out (set once by
/// the viewer from its Platform): the browser hands scenes on as links, puts
/// screenshots in its downloads and has no Quit; the desktop the reverse.
struct PlatformUi {
  bool browser = false;
  bool sceneLinks = false;
  bool screenshotFolder = true;
  bool quit = true;
  /// File ▸ Export animation… (the desktop; the browser build has no FFmpeg).
  bool animationExport = false;
};

/// What the panels remember between frames that is not part of the scene.
struct UiState {
  PlatformUi platform;
  bool panelsVisible = true;
  bool helpOpen = false;
  bool aboutOpen = false;
  int selectedObject = 0;
  /// The light the arrow keys move (L selects the next); kept within the scene's lights.
  int selectedLight = 0;
  /// "Match highlight size": in Blinn-Phong, each object's exponent is the
  /// core's e'(α) for the Phong α kept here, so switching models keeps the
  /// highlight's size.
  bool matchHighlight = false;
  std::vector<float> phongShininess;
  ScreenshotSettings screenshot;
  std::string lastScreenshot;  ///< path of the last screenshot written
  std::string sceneName;       ///< shown in the title and the menu bar
  /// Set while a point of the 3D view is dragging a light, for the panel to highlight it.
  std::optional<int> activeLight;
  TeachState teach;  ///< the Teach menu's windows and switches
  LessonUi lesson;   ///< the open lesson's bar and notes
  PresentationSettings presentation;
  Theme theme = Theme::Dark;  ///< View ▸ Theme, whether presentation mode is on or not
  /// View ▸ Language: a shipped language's code, or empty to follow the
  /// system's or the browser's (Platform::preferredLanguages).
  std::string language;
  ModelFileUi model;
  AnimationExportUi animationExport;  ///< File ▸ Export animation…
  WebglExportUi webglExport;          ///< File ▸ Export as WebGL page…
  bool canUndo = false;               ///< for the Edit menu
  bool canRedo = false;
  /// The sidebar's width and the font size it was drawn with, so a change of
  /// UI scale (presentation mode) scales the width too.
  float sidebarWidth = 0.0f;
  float sidebarFontSize = 0.0f;
};

/// What the user asked for this frame; the viewer carries it out after the
/// panels are drawn, so panels never touch files, GL or the window.
struct UiActions {
  /// Menu items and buttons that ask for a command (ui/commands.hpp), in order.
  std::vector<Command> commands;
  bool presentationChanged = false;         ///< UiState::presentation was edited
  bool themeChanged = false;                ///< UiState::theme was chosen
  bool languageChanged = false;             ///< UiState::language was chosen
  bool modelNormalsChanged = false;         ///< UiState::model's normal choice was edited (applied on release)
  std::optional<std::string> builtinScene;  ///< id to load
  std::optional<std::size_t> goToStep;      ///< a step chosen in the lesson's list
  bool lessonTextEdited = false;            ///< LessonUi's step title or notes were typed in
  bool startAnimationExport = false;        ///< Export in the Export animation window
  bool cancelAnimationExport = false;       ///< its Cancel
  bool exportWebglPage = false;             ///< Export… in the Export as WebGL page window

  void ask(Command c) { commands.push_back(c); }
};

/// The view the panels leave for the 3D scene, in window pixels.
struct ViewRect {
  float x = 0.0f;
  float y = 0.0f;
  float width = 0.0f;
  float height = 0.0f;
};

}  // namespace lightlab
