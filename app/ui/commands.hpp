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

/// The command a key press asks for, if any. `typing`: a text field has
/// the keyboard, so plain letters and Tab belong to it. `inLesson`: a
/// lesson is open, so its keys step through it (a presenter clicker sends
/// Page Down / Page Up, some → / ←; a keyboard also Space / Backspace).
std::optional<Command> commandForKey(const KeyEvent& event, bool typing, bool inLesson = false);

}  // namespace lightlab
