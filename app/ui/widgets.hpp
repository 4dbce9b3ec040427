#pragma once

#include "lightlab/parameters.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <span>
#include <string>
#include <string_view>

struct ImGuiInputTextCallbackData;
struct ImVec4;

namespace lightlab::widgets {

/// A shaded band on a logarithmic slider, between two values, with a label.
struct SliderBand {
  float from;
  float to;
  const char* label;
  unsigned int colour;  ///< ImU32
};

/// A slider that moves in log space through core's logSliderToValue over
/// `range`; shows the value, and marks `bands` and decade ticks under it.
/// Ctrl+click resets it to range.defaultValue (typing the slider position
/// would make no sense); use the field beside it for an exact value.
/// Returns true when the value changed.
bool logSlider(const char* label, float* value, const ParameterRange& range, std::span<const SliderBand> bands);

/// SliderFloat over a ParameterRange. Ctrl+click resets the value to
/// `resetTo`, or range.defaultValue (each component for slider3); the caller
/// checks the result as for any other change. A value typed in (keyboard
/// focus + Enter) may go past the slider's ends but is kept within what a
/// scene file may hold (range.fileMin(), fileMax()), so a saved scene loads.
bool slider(const char* label, float* value, const ParameterRange& range, const char* format = "%.2f",
            std::optional<float> resetTo = std::nullopt);
bool slider3(const char* label, glm::vec3* value, const ParameterRange& range, const char* format = "%.2f",
             std::optional<glm::vec3> resetTo = std::nullopt);

/// A challenge's slider: ImGui's SliderFloat (`components` 1) or SliderFloat3
/// over [min, max], always clamped, in log space when `logarithmic`, named
/// `name` for a screen reader (the row's label is drawn above it). Ctrl+click
/// types a value, as ImGui's own does.
bool clampedSlider(const char* label, const char* name, glm::vec3* value, int components, float min, float max,
                   const char* format, bool logarithmic);

/// ImGui::SliderFloat over [min, max] for a setting that is not a scene
/// parameter (a divider, a gain, an angle), always clamped, recorded for
/// the mirror; `name` when the label is hidden or too short to say it.
bool rangeSlider(const char* label, float* value, float min, float max, const char* format, bool logarithmic = false,
                 const char* name = nullptr);
/// ImGui::SliderInt over [min, max] (segments, which light), the same way.
bool intSlider(const char* label, int* value, int min, int max, const char* name = nullptr);
/// ImGui::InputInt2 (a width and a height): two number fields of the mirror,
/// named `first` and `second`.
bool intFields2(const char* label, int value[2], const char* first, const char* second);
/// A combo box of `options` (BeginCombo and a Selectable each): a <select>
/// of the mirror. `preview`: what the closed box shows, else the option.
/// Returns true when `*index` changed.
bool combo(const char* label, int* index, std::span<const std::string> options, const char* preview = nullptr,
           const char* name = nullptr);

/// Call just before a slider `width` pixels wide (no SetNextItemWidth in
/// between): true when it was Ctrl+clicked. While Ctrl is held an invisible
/// button over the slider's frame takes the click, because Dear ImGui 1.86
/// turns a Ctrl+click on a slider into text input and offers no hook.
bool ctrlClickedNext(const char* id, float width);

// colour3, intensity3 and slider3 are rows of three fields and a label. Where
// the fields would be too narrow for their numbers beside the label (a
// narrow sidebar, 200 % text), the label goes on a line of its own above
// them and the fields take the whole width.

/// An RGB colour with each component in [range.min, range.max] (reflectances, the background).
bool colour3(const char* label, glm::vec3* value, const ParameterRange& range);
/// An RGB intensity ≥ 0 (L_a, L_d, L_s), beyond 1 allowed up to range.max.
bool intensity3(const char* label, glm::vec3* value, const ParameterRange& range);

/// Before a radio button labelled `nextLabel`: SameLine() when it still
/// ends within `rowWidth` of the window's left content edge, else nothing
/// (it starts the next row). For rows of choices in windows sized to their
/// content, which would otherwise grow as wide as the whole row.
void sameLineIfFits(const char* nextLabel, float rowWidth);

/// Before the next item of a row, `nextWidth` wide: SameLine() when it
/// still fits before the window's right content edge, else nothing, so it
/// starts the next row (at `wrapX` from the window's left when that is
/// above 0: under a label column). For the sidebar's rows of choices and
/// buttons, which at 200 % text (presentation mode ×2, WCAG 1.4.4) would
/// run past its edge and be cut off.
void sameLineOrWrap(float nextWidth, float wrapX = 0.0f);

/// After a row's label (ImGui::TextUnformatted): the first choice,
/// `firstChoice`, goes in the label column beside it when it fits there,
/// else on the next row from the left edge. Returns the column the row's
/// other choices wrap to (sameLineOrWrap's wrapX): labelColumn() or 0.
float besideLabel(const char* firstChoice);
/// The width of a radio button or checkbox with its label, and of a button.
float choiceWidth(const char* label);
float buttonWidth(const char* label);

// The panels' buttons, boxes, choices and sections: Dear ImGui's own, each
// recorded for the accessible mirror as it is drawn (ui/accessible_controls)
// and operated from it. Panels use these rather than ImGui's directly, so
// that every control they draw reaches a screen reader. Each returns what
// ImGui's returns; a press or value from the mirror returns the same.

/// ImGui::Button (width/height 0: fit the label). `name`: what a screen
/// reader says when the label is a symbol ("x" -> "Remove this operation").
bool button(const char* label, float width = 0.0f, float height = 0.0f, const char* name = nullptr);
bool smallButton(const char* label, const char* name = nullptr);
/// ImGui::ArrowButton; `dir` an ImGuiDir.
bool arrowButton(const char* id, int dir, const char* name);
bool checkbox(const char* label, bool* value);
/// ImGui::RadioButton, one choice of `group` ("Lighting model").
bool radio(const char* group, const char* label, bool active);
/// ImGui::CollapsingHeader: a panel's heading, opened and closed from the mirror too.
bool section(const char* label, bool defaultOpen);
/// ImGui::TreeNodeEx inside a panel (a light); TreePop when true.
bool treeSection(const char* label, bool defaultOpen);

/// ImGui::BeginMenu: a menu of the menu bar, opened and closed from the
/// mirror too; call endMenu() when true. Its items are menuItem()s.
bool beginMenu(const char* label, bool enabled = true);
void endMenu();
/// ImGui::MenuItem. `checked`: the item is a switch in that state (View ▸
/// Panels); none for a plain command. A press from the mirror closes the
/// menu, as a click does.
bool menuItem(const char* label, const char* shortcut = nullptr, std::optional<bool> checked = std::nullopt,
              bool enabled = true);

/// ImGui::BeginPopup for a popup of menuItem()s opened by a button (the
/// lesson's steps): `name` is the menu's name for a screen reader. Call
/// endPopup() when true.
bool beginPopupMenu(const char* id, const char* name);
void endPopupMenu();

/// ImGui::InputTextWithHint / InputTextMultiline on a std::string (imgui_stdlib),
/// typed in from the mirror too: a text the page's field holds replaces
/// `text` before the field is drawn, and the call returns true as if it
/// had been typed here. `name`: what a screen reader calls the field when
/// its label is hidden ("##code" -> "Your function"). `flags`, `callback`
/// and `user` are ImGui's (ImGuiInputTextFlags, ImGuiInputTextCallback).
/// With ImGuiInputTextFlags_ReadOnly the page's field is read-only too and
/// text from it is not taken (Show code's shaders).
bool inputText(const char* label, const char* hint, std::string* text, const char* name = nullptr);
bool inputTextMultiline(const char* label, std::string* text, float width, float height, const char* name,
                        int flags = 0, int (*callback)(ImGuiInputTextCallbackData*) = nullptr, void* user = nullptr);

/// Text to read, not to type: `text` (code, lines of it) in a box of a
/// field's colours, `width` × `height`, soft-wrapped at its edge and
/// scrolling down; a read-only text area of the page's mirror named `name`.
void codeText(const char* id, const std::string& text, float width, float height, const char* name);

/// `words` with a line break wherever the next word would end past `width`
/// (pixels, in the current font), and between any two Chinese characters as
/// Chinese is set: what text() does for wrapped text, for a label that
/// Dear ImGui draws but does not wrap (a selectable's).
std::string linesBrokenAt(std::string_view words, float width);

/// ImGui::TextUnformatted, and the words for a screen reader too (a
/// lesson's notes, a score, a verdict). `wrapped`: wrapped at the window's edge.
void text(std::string_view words, bool wrapped = false);
/// widgets::text that a screen reader announces when it appears (a notice):
/// at once when `urgent` (an error: role=alert), else when it is idle (role=status).
void announcement(std::string_view words, bool urgent);
/// For a screen reader, the last item (a progress bar: a score) as `words`.
void describeAsText(std::string_view words);
/// widgets::text in `colour` (a verdict's green or red) or the theme's
/// disabled colour: the same words for a screen reader.
void textColored(const ImVec4& colour, std::string_view words);
void textDisabled(std::string_view words);
/// ImGui::Selectable (a row to click: a test case): a button of the mirror,
/// named `name` when the label alone does not say what it is.
bool selectable(const char* label, bool selected, const char* name = nullptr);

/// Moves the current window (just after Begin) back within the screen's
/// work area where it has grown past an edge: a window sized to its
/// contents grows after it was placed (a message, a language's longer
/// lines, presentation mode's larger font), and would hang off the screen.
void keepWindowOnScreen();

/// The current window's title as a heading of the mirror (Shortcuts,
/// Challenge), and, with `open`, a Close button for its title bar's ×.
void windowHeading(const char* title, bool* open = nullptr);

/// A "(?)" after the previous item with `text` as its tooltip.
void helpMarker(const char* text);

/// A tooltip on the previous item when hovered.
void tooltip(const char* text);
void tooltip(std::string_view text);  ///< the same, for text that is not a C string

/// Width for a label column so sliders line up.
float labelColumn();

}  // namespace lightlab::widgets
