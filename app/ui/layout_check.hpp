#pragma once

// Text that does not fit: a translation longer than the English runs past
// its panel's edge or its button's frame, or has characters the font
// cannot draw (Dear ImGui draws '?'). Read off the controls the widgets
// record (ui/accessible_controls), which know each item's rectangle, its
// window's visible part and, for a label inside a frame of its own width,
// the label's width and the room it has; the glyphs from the font. For the translation tests: the
// viewer's script command `check-layout FILE` (viewer/script.hpp) writes
// what this finds in the frame on screen.

#include "ui/accessible_controls.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lightlab {

/// One problem a line, naming the control and by how many pixels it is out
/// (called while Dear ImGui's context and font are there: the glyphs are
/// looked up in its font):
///   "button \"Exportieren\": its label is 14 px wider than its frame"
///   "text \"Die Szene ...\": runs 38 px past its window's right edge"
///   "section \"材质\": 2 characters without a glyph (drawn as '?'): 材质"
/// Half a pixel of rounding is allowed.
std::vector<std::string> layoutProblems(std::span<const accessible::Control> controls);

/// The characters of `text` that the current Dear ImGui font draws as its
/// fallback glyph, each once (UTF-8); empty when every one has its own.
/// Line breaks and tabs are not drawn and need none.
std::string glyphsMissingFromFont(std::string_view text);

}  // namespace lightlab
