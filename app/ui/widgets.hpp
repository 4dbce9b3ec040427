#pragma once

#include "lightlab/parameters.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <span>
#include <string_view>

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

/// Call just before a slider `width` pixels wide (no SetNextItemWidth in
/// between): true when it was Ctrl+clicked. While Ctrl is held an invisible
/// button over the slider's frame takes the click, because Dear ImGui 1.86
/// turns a Ctrl+click on a slider into text input and offers no hook.
bool ctrlClickedNext(const char* id, float width);

/// An RGB colour with each component in [range.min, range.max] (reflectances, the background).
bool colour3(const char* label, glm::vec3* value, const ParameterRange& range);
/// An RGB intensity ≥ 0 (L_a, L_d, L_s), beyond 1 allowed up to range.max.
bool intensity3(const char* label, glm::vec3* value, const ParameterRange& range);

/// Before a radio button labelled `nextLabel`: SameLine() when it still
/// ends within `rowWidth` of the window's left content edge, else nothing
/// (it starts the next row). For rows of choices in windows sized to their
/// content, which would otherwise grow as wide as the whole row.
void sameLineIfFits(const char* nextLabel, float rowWidth);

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

/// A "(?)" after the previous item with `text` as its tooltip.
void helpMarker(const char* text);

/// A tooltip on the previous item when hovered.
void tooltip(const char* text);
void tooltip(std::string_view text);  ///< the same, for text that is not a C string

/// Width for a label column so sliders line up.
float labelColumn();

}  // namespace lightlab::widgets
