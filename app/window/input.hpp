#pragma once

namespace lightlab {

/// The keys the viewer binds, independent of GLFW's codes (the window
/// translates them), so nothing outside app/window/ needs a GLFW header.
/// Letters are physical US-layout positions, as GLFW reports them.
enum class Key {
  Unknown,
  Tab,
  Escape,
  Home,
  End,
  PageUp,
  PageDown,
  Left,
  Right,
  Up,
  Down,
  Space,
  Backspace,
  Plus,   ///< = and + on the main keys, + on the keypad
  Minus,  ///< - on the main keys and the keypad
  F1,
  F5,
  F6,
  F9,
  F11,
  F12,
  E,
  F,
  L,
  N,
  O,
  Q,
  R,
  S,
  Y,
  Z,
};

struct KeyMods {
  bool ctrl = false;
  bool shift = false;
  bool alt = false;
};

/// A key press (or auto-repeat) delivered to the app.
struct KeyEvent {
  Key key = Key::Unknown;
  KeyMods mods;
  bool repeat = false;
};

/// "F12", "Ctrl+Shift+S": parses the names a --script file uses (and
/// keyName writes). Unknown names give Key::Unknown.
KeyEvent parseKeyChord(const char* text);
const char* keyName(Key key);

}  // namespace lightlab
