#pragma once

// The viewer's commands, in one table: each has its menu label, its keys
// and its line in Help ▸ Shortcuts, so the three can never disagree. The
// menus and the keyboard both hand the viewer a Command; the viewer carries
// each out in one place (viewer/viewer_app.cpp, run()).

#include "window/input.hpp"

#include <optional>
#include <span>
#include <string>

namespace lightlab {

enum class Command {
  OpenScene,
  SaveScene,
  CopyLink,
  Screenshot,
  ExportAnimation,
  ExportWebglPage,
  ReloadShaders,
  Quit,
  Undo,
  Redo,
  TogglePanels,
  FullScreen,
  Escape,
  Presentation,
  FrameCamera,
  ResetCamera,
  // The keyboard's way to do what the mouse does in the 3D view (WCAG 2.5.7:
  // no drag needed): orbit, zoom, pick a light and move it.
  OrbitLeft,
  OrbitRight,
  OrbitUp,
  OrbitDown,
  ZoomIn,
  ZoomOut,
  SelectNextLight,
  LightLeft,
  LightRight,
  LightUp,
  LightDown,
  LightNearer,
  LightFarther,
  KeyboardToPanels,
  Help,
  // A lesson's (ui/lesson_panel.hpp): their keys act only while one is open,
  // and then before the others (Home is Reset camera otherwise).
  NextStep,
  PreviousStep,
  FirstStep,
  LastStep,
  ToggleNotes,
  AddStep,
  UpdateStep,
  MoveStepUp,
  MoveStepDown,
  DeleteStep,
  SaveLesson,
  CloseLesson,
};

/// A key with exactly these modifiers (Ctrl+S is not Ctrl+Shift+S).
struct CommandKey {
  Key key = Key::Unknown;
  bool ctrl = false;
  bool shift = false;
};

struct CommandInfo {
  Command id;
  const char* menuLabel;  ///< the menu item's text
  const char* help;       ///< Help ▸ Shortcuts' "Does" column
  CommandKey keys[3];     ///< Key::Unknown: unused
  bool whileTyping;       ///< also while a text field has the keyboard
  bool repeats;           ///< a held key repeats it
  bool desktopOnly;       ///< no sense in a web page (Quit, shader files)
  bool lessonOnly;        ///< only while a lesson is open
};

std::span<const CommandInfo> commandTable();
const CommandInfo& commandInfo(Command command);

/// "F12, Ctrl+S": the keys as menus and Help write them.
std::string shortcutText(const CommandInfo& info);

/// Where the keyboard is, for commandForKey.
struct KeyboardFocus {
  /// A text field has the keyboard: plain letters and Tab belong to it.
  bool typing = false;
  /// A lesson is open, so its keys step through it (a presenter clicker
  /// sends Page Down / Page Up, some → / ←; a keyboard also Space /
  /// Backspace), before the view's arrow keys.
  bool inLesson = false;
  /// A panel has the keyboard (clicked, or F6): the arrows, Space and
  /// Backspace move and press in it, not in the view. A lesson's keys
  /// still step it.
  bool panels = false;
};

/// The command a key press asks for, if any.
std::optional<Command> commandForKey(const KeyEvent& event, KeyboardFocus focus);

/// Whether a command edits the scene (a light's move): it is carried out
/// with the panels' edits of a frame, so each press is one undo step.
bool editsScene(Command command);

}  // namespace lightlab
