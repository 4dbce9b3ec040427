#pragma once

#include "lightlab/parameters.hpp"

#include <glm/vec3.hpp>

#include <span>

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
/// Ctrl+click is off (it would type the slider position); use the field
/// beside it for an exact value. Returns true when the value changed.
bool logSlider(const char* label, float* value, const ParameterRange& range, std::span<const SliderBand> bands);

/// SliderFloat over a ParameterRange.
bool slider(const char* label, float* value, const ParameterRange& range, const char* format = "%.2f");
bool slider3(const char* label, glm::vec3* value, const ParameterRange& range, const char* format = "%.2f");

/// An RGB colour with values in [0,1] (reflectances).
bool colour3(const char* label, glm::vec3* value);
/// An RGB intensity ≥ 0 (L_a, L_d, L_s), beyond 1 allowed up to range.max.
bool intensity3(const char* label, glm::vec3* value, const ParameterRange& range);

/// A "(?)" after the previous item with `text` as its tooltip.
void helpMarker(const char* text);

/// A tooltip on the previous item when hovered.
void tooltip(const char* text);

/// Width for a label column so sliders line up.
float labelColumn();

}  // namespace lightlab::widgets
