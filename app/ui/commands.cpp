#include "ui/commands.hpp"

#include "lightlab/translation.hpp"

#include <algorithm>

namespace lightlab {

namespace {

constexpr CommandKey kNone{};
// Names and help in English, marked for the catalogs; shown through trLabel and tr.
using i18n::trNoop;

// Menu order within each menu is the menus' own; this is the order of Help.
// clang-format off
constexpr CommandInfo kCommands[] = {
    {Command::TogglePanels, trNoop("Panels"), trNoop("Hide / show the panels (for the projector)"),
     {{Key::Tab}, kNone}, false, false, false, false},
    {Command::FullScreen, trNoop("Full screen"), trNoop("Full screen on / off"),
     {{Key::F11}, kNone}, true, false, false, false},
    {Command::Escape, trNoop("Close"), trNoop("Close Help, or leave full screen"),
     {{Key::Escape}, kNone}, true, true, false, false},
    {Command::Screenshot, trNoop("Screenshot"), trNoop("Screenshot (settings in the Screenshot panel)"),
     {{Key::F12}, {Key::S, true}}, true, false, false, false},
    {Command::ExportAnimation, trNoop("Export animation..."),
     trNoop("An animation of one parameter (α, k_s, a light's orbit, the camera's) as MP4, WebM, GIF or PNG frames"),
     {kNone, kNone}, true, false, true, false},
    {Command::ExportWebglPage, trNoop("Export as WebGL page..."),
     trNoop("The scene as one HTML file of plain WebGL (its shaders, numbers and meshes) for a student's own program; "
     "Teach > Show code shows its shaders"),
     {{Key::E, true}, kNone}, true, false, false, false},
    {Command::OpenScene, trNoop("Open scene or model..."),
     trNoop("Open a scene (.json, or a PNG that LightLab saved) or a glTF model (.gltf, .glb)"),
     {{Key::O, true}, {Key::O, true, true}}, true, true, false, false},
    {Command::SaveScene, trNoop("Save scene as..."), trNoop("Save the scene as JSON"),
     {{Key::S, true, true}, kNone}, true, true, false, false},
    {Command::CopyLink, trNoop("Copy link to this scene"),
     trNoop("A web address that opens exactly this scene: for a course page, a mail or a chat"),
     {kNone, kNone}, true, true, false, false},
    {Command::Undo, trNoop("Undo"), trNoop("Undo the last change made with the panels (a whole slider drag is one step)"),
     {{Key::Z, true}, kNone}, false, true, false, false},
    {Command::Redo, trNoop("Redo"), trNoop("Redo"),
     {{Key::Y, true}, {Key::Z, true, true}}, false, true, false, false},
    {Command::Presentation, trNoop("Presentation mode"), trNoop("Presentation mode: larger UI (View menu: ×1.5 / ×2; View > Theme for the colours)"),
     {{Key::F9}, kNone}, true, false, false, false},
    {Command::FrameCamera, trNoop("Frame object"), trNoop("Frame the object"),
     {{Key::F}, kNone}, false, true, false, false},
    {Command::ResetCamera, trNoop("Reset camera"), trNoop("Reset the camera to the scene's"),
     {{Key::R}, {Key::Home}}, false, true, false, false},
    {Command::OrbitLeft, trNoop("Orbit left"), trNoop("Orbit the camera 5° left"), {{Key::Left, true}, kNone}, false, true, false, false},
    {Command::OrbitRight, trNoop("Orbit right"), trNoop("Orbit the camera 5° right"), {{Key::Right, true}, kNone}, false, true, false, false},
    {Command::OrbitUp, trNoop("Orbit up"), trNoop("Orbit the camera 5° up"), {{Key::Up, true}, kNone}, false, true, false, false},
    {Command::OrbitDown, trNoop("Orbit down"), trNoop("Orbit the camera 5° down"), {{Key::Down, true}, kNone}, false, true, false, false},
    {Command::ZoomIn, trNoop("Zoom in"), trNoop("Zoom in (the camera a tenth nearer its target)"),
     {{Key::Plus}, {Key::Plus, false, true}}, false, true, false, false},
    {Command::ZoomOut, trNoop("Zoom out"), trNoop("Zoom out"), {{Key::Minus}, kNone}, false, true, false, false},
    {Command::SelectNextLight, trNoop("Select next light"), trNoop("Select the next light, for the arrow keys"),
     {{Key::L}, kNone}, false, false, false, false},
    {Command::LightLeft, trNoop("Move light left"), trNoop("Move the selected light left (directional: turn it); in a lesson ← steps"),
     {{Key::Left}, kNone}, false, true, false, false},
    {Command::LightRight, trNoop("Move light right"), trNoop("Move the selected light right; in a lesson → steps"),
     {{Key::Right}, kNone}, false, true, false, false},
    {Command::LightUp, trNoop("Move light up"), trNoop("Move the selected light up"), {{Key::Up}, kNone}, false, true, false, false},
    {Command::LightDown, trNoop("Move light down"), trNoop("Move the selected light down"), {{Key::Down}, kNone}, false, true, false, false},
    {Command::LightNearer, trNoop("Move light nearer"), trNoop("Move the selected point light towards the camera"),
     {{Key::Up, false, true}, kNone}, false, true, false, false},
    {Command::LightFarther, trNoop("Move light farther"), trNoop("Move the selected point light away from the camera"),
     {{Key::Down, false, true}, kNone}, false, true, false, false},
    {Command::KeyboardToPanels, trNoop("Keyboard to the panels"),
     trNoop("The keyboard to the panels, then the menu bar, then back to the view (arrows move, Space or Enter press)"),
     {{Key::F6}, kNone}, true, false, true, false},  // the page's Tab does this, and a browser keeps F6
    {Command::ReloadShaders, trNoop("Reload shaders"), trNoop("Reload shaders (errors are shown; the last good ones stay)"),
     {{Key::F5}, kNone}, true, true, true, false},
    {Command::Help, trNoop("Shortcuts"), trNoop("This help"),
     {{Key::F1}, kNone}, true, true, false, false},
    {Command::Quit, trNoop("Quit"), trNoop("Quit (the scene and layout are kept for next time)"),
     {{Key::Q, true}, kNone}, true, true, true, false},
    {Command::NextStep, trNoop("Next step"), trNoop("Next step of the lesson"),
     {{Key::PageDown}, {Key::Right}, {Key::Space}}, false, true, false, true},
    {Command::PreviousStep, trNoop("Previous step"), trNoop("Previous step (returns to it as written)"),
     {{Key::PageUp}, {Key::Left}, {Key::Backspace}}, false, true, false, true},
    {Command::FirstStep, trNoop("First step"), trNoop("First step of the lesson"),
     {{Key::Home}, kNone}, false, false, false, true},
    {Command::LastStep, trNoop("Last step"), trNoop("Last step of the lesson"),
     {{Key::End}, kNone}, false, false, false, true},
    {Command::ToggleNotes, trNoop("Lecturer's notes"), trNoop("Show / hide the lecturer's notes"),
     {{Key::N}, kNone}, false, false, false, true},
    {Command::AddStep, trNoop("Add the current state as a step"), "",
     {kNone, kNone}, true, false, false, true},
    {Command::UpdateStep, trNoop("Update this step to the current state"), "",
     {kNone, kNone}, true, false, false, true},
    {Command::MoveStepUp, trNoop("Move step up"), "", {kNone, kNone}, true, false, false, true},
    {Command::MoveStepDown, trNoop("Move step down"), "", {kNone, kNone}, true, false, false, true},
    {Command::DeleteStep, trNoop("Delete step"), "", {kNone, kNone}, true, false, false, true},
    {Command::SaveLesson, trNoop("Save lesson as..."), trNoop("Save the lesson as JSON"),
     {kNone, kNone}, true, false, false, true},
    {Command::CloseLesson, trNoop("Close lesson"), trNoop("Close the lesson (the scene on screen stays)"),
     {kNone, kNone}, true, false, false, true},
};
// clang-format on

// A key's name as a keyboard of the language labels it (German's Pos1,
// Bild↑); letters, F-keys, Tab and Esc as they are. input.cpp's names stay
// English: scripts name keys with them.
const char* shownKeyName(Key key) {
  switch (key) {
    case Key::Home: return i18n::trc("key", "Home");
    case Key::End: return i18n::trc("key", "End");
    case Key::PageUp: return i18n::trc("key", "PageUp");
    case Key::PageDown: return i18n::trc("key", "PageDown");
    case Key::Left: return i18n::trc("key", "Left");
    case Key::Right: return i18n::trc("key", "Right");
    case Key::Up: return i18n::trc("key", "Up");
    case Key::Down: return i18n::trc("key", "Down");
    case Key::Space: return i18n::trc("key", "Space");
    case Key::Backspace: return i18n::trc("key", "Backspace");
    default: return keyName(key);
  }
}

std::string keyText(const CommandKey& k) {
  std::string text;
  // The modifiers as a keyboard of the language labels them (German's Strg, Umschalt).
  if (k.ctrl) {
    text += std::string(i18n::trc("key", "Ctrl")) + "+";
  }
  if (k.shift) {
    text += std::string(i18n::trc("key", "Shift")) + "+";
  }
  return text + shownKeyName(k.key);
}

}  // namespace

std::span<const CommandInfo> commandTable() {
  return kCommands;
}

const CommandInfo& commandInfo(Command command) {
  return *std::find_if(std::begin(kCommands), std::end(kCommands),
                       [command](const CommandInfo& c) { return c.id == command; });
}

std::string shortcutText(const CommandInfo& info) {
  std::string text;
  for (const CommandKey& k : info.keys) {
    // Shift+= is how most layouts type +: bound, but "+" says it.
    if (k.key != Key::Unknown && !(k.key == Key::Plus && k.shift)) {
      text += (text.empty() ? "" : ", ") + keyText(k);
    }
  }
  return text;
}

bool editsScene(Command command) {
  switch (command) {
    case Command::LightLeft:
    case Command::LightRight:
    case Command::LightUp:
    case Command::LightDown:
    case Command::LightNearer:
    case Command::LightFarther: return true;
    default: return false;
  }
}

std::optional<Command> commandForKey(const KeyEvent& event, KeyboardFocus focus) {
  const bool panelKey = event.key == Key::Left || event.key == Key::Right || event.key == Key::Up ||
                        event.key == Key::Down || event.key == Key::Space || event.key == Key::Backspace;
  const bool typing = focus.typing;
  // A lesson's keys first while one is open (a clicker keeps stepping after
  // the lecturer touched a slider); never when none is.
  for (const bool lessonPass : {true, false}) {
    if (lessonPass && !focus.inLesson) {
      continue;
    }
    if (!lessonPass && focus.panels && panelKey && !event.mods.ctrl) {
      return std::nullopt;  // Dear ImGui's keyboard navigation moves and presses with them
    }
    for (const CommandInfo& c : kCommands) {
      if (c.lessonOnly != lessonPass) {
        continue;
      }
      for (const CommandKey& k : c.keys) {
        if (k.key == Key::Unknown || k.key != event.key || k.ctrl != event.mods.ctrl || k.shift != event.mods.shift) {
          continue;
        }
        if ((typing && !c.whileTyping) || (event.repeat && !c.repeats)) {
          return std::nullopt;
        }
        return c.id;
      }
    }
  }
  return std::nullopt;
}

}  // namespace lightlab
