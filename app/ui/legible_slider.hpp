#pragma once

#include <imgui.h>

namespace lightlab::widgets {

/// Dear ImGui's SliderFloat, SliderFloat3 and SliderInt, with the value kept
/// legible where the grab passes under it.
///
/// Dear ImGui 1.86 draws a slider's value over its grab in the text colour,
/// so where the grab is under the digits they stand on the grab's colour. No
/// theme can hold both that text at 4.5:1 (WCAG 1.4.3) and the grab at 3:1
/// against its field (1.4.11): with white text on a dark field the grab would
/// have to be lighter than the field for one and darker for the other. So the
/// value is drawn once more, ringed by the field's own colour: the digits
/// always stand on the field, and the grab shows around and between them.
/// Same IDs, same behaviour, same return values as ImGui's own.
bool legibleSliderFloat(const char* label, float* value, float min, float max, const char* format = "%.3f",
                        ImGuiSliderFlags flags = ImGuiSliderFlags_None);
bool legibleSliderFloat3(const char* label, float value[3], float min, float max, const char* format = "%.3f",
                         ImGuiSliderFlags flags = ImGuiSliderFlags_None);
/// `format` is an integer's ("%d"): ImGui's patching of a float's "%.0f" is not repeated here.
bool legibleSliderInt(const char* label, int* value, int min, int max, const char* format = "%d",
                      ImGuiSliderFlags flags = ImGuiSliderFlags_None);

}  // namespace lightlab::widgets
