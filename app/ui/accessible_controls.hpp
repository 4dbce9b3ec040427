#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab::accessible {

// The panels' controls as a screen reader needs them: each control the
// panels draw, in their order, with its role, name and value. The widgets
// record them as they draw them (ui/widgets), so the list is the panels
// themselves, frame by frame, and never a second description of them that
// could drift. The web page mirrors the list as HTML elements over the
// canvas (platform/web_platform, web/page.js); what a student does to those
// elements (a screen reader's "set value", a key, a switch) comes back as
// an Input, which the control's widget applies when it is next drawn,
// exactly as if it had been clicked or dragged there: the same clamping,
// the same checks, the same undo step.

enum class Role {
  Section,  ///< a collapsing header or tree node: a heading with a disclosure button
  Button,
  Checkbox,
  Radio,      ///< one choice of `group`
  Slider,     ///< a range [min, max]; `valueText` is what the slider shows
  Number,     ///< a field for an exact number
  Heading,    ///< a window's title (Shortcuts, Challenge): `level` as for a section
  Text,       ///< words the panels show that a control does not say: a lesson's notes, a score, a verdict
  Menu,       ///< a menu of the menu bar (or a submenu): `checked` while it is open
  MenuItem,   ///< an item of the open menu `group`; `description` its keys; `checkable` for a switch
  TextField,  ///< text to type in: `valueText` is the text; `multiline` for an editor (the exercise's code)
  Combo,      ///< one of the lines of `valueText`; `value` the chosen one's index
};

struct Control {
  std::uint32_t key = 0;  ///< Dear ImGui's ID of the control: stable from frame to frame
  Role role = Role::Button;
  std::string name;           ///< the label as drawn (without ImGui's "##" part)
  std::string group;          ///< Radio: the choice's name ("Lighting model"); Slider: the row's label
  std::string description;    ///< the tooltip's text, when the control has one
  bool checked = false;       ///< Checkbox, Radio; Section: expanded; Menu: open; MenuItem: on
  bool checkable = false;     ///< MenuItem: a switch (View ▸ Panels), so `checked` is its state
  bool multiline = false;     ///< TextField: lines of text (a textarea)
  bool readOnly = false;      ///< TextField: to read and select, not to type in (Show code's shaders)
  bool closesWindow = false;  ///< Button: a window's Close (its title bar's ×), which the page focuses when it opens
  bool disabled = false;
  int level = 2;  ///< Section: heading level (2 a panel, 3 inside one)
  float value = 0.0f, min = 0.0f, max = 0.0f, step = 0.0f;
  std::string valueText;
  /// Where it was drawn, in the window's pixels (Dear ImGui's coordinates).
  float left = 0.0f, top = 0.0f, right = 0.0f, bottom = 0.0f;
  /// ImGui's last item when it was recorded (a row's components share it):
  /// what a tooltip drawn next belongs to.
  std::uint32_t item = 0;
  /// For ui/layout_check (translations that do not fit): the part of the
  /// screen its window shows, left to right (its clip rectangle within the
  /// main viewport); a label drawn inside a frame of a width of its own (a
  /// sized button, a section's header): the label's width and the room the
  /// frame gives it (0 and 0 where the item is sized to its label).
  float shownLeft = 0.0f, shownRight = 0.0f;
  float labelWidth = 0.0f, labelRoom = 0.0f;
};

struct Input {
  enum class Kind {
    Activate,  ///< a press: a button pressed, a box toggled, a choice made, a section opened or closed
    SetValue,  ///< a slider moved or a number typed to `value`
    Step,      ///< a slider moved `value` steps (an arrow key ±1, Page Up/Down ±10), the widget's own steps
    SetText,   ///< a text field's whole text is now `text`
  };
  std::uint32_t key = 0;
  Kind kind = Kind::Activate;
  float value = 0.0f;
  std::string text;
};

/// Recording is off until a caller that reads the list turns it on (the web
/// page; tests): off, record() and the take functions cost a branch.
void setRecording(bool on);
bool recording();

/// At the start of a frame's panels: the list starts empty.
void beginFrame();
/// A control drawn this frame.
void record(Control control);
/// A tooltip for ImGui's item `item`: the description of the controls
/// recorded last, when they are that item (else it is some other item's).
void describeLast(std::string_view text, std::uint32_t item);
/// The controls of the last frame that ended (endFrame), in drawing order.
const std::vector<Control>& controls();
/// At the end of a frame's panels; true when the list differs from the last
/// frame's (a value, a name, a place), i.e. the mirror needs updating.
bool endFrame();

/// From the mirror: applied by the control's widget when it is next drawn.
/// Input for a control that is not drawn again is dropped after a frame.
void post(Input input);
/// For widgets: a press waiting for the control `key`.
bool takeActivate(std::uint32_t key);
/// For widgets: a value waiting for the control `key`.
std::optional<float> takeValue(std::uint32_t key);
/// For widgets: steps waiting for the control `key` (their sum).
std::optional<float> takeSteps(std::uint32_t key);
/// For widgets: the text waiting for the field `key` (the last one typed).
std::optional<std::string> takeText(std::uint32_t key);
/// True while input waits (the viewer draws a frame to apply it).
bool inputWaiting();

/// The list as JSON for the page: [{"k":key,"r":"slider","n":name,...}].
std::string controlsJson(const std::vector<Control>& controls);

/// A label as the user reads it: "Grade##exercise" -> "Grade", "###light" -> "".
std::string visibleName(std::string_view label);

}  // namespace lightlab::accessible
