#pragma once

// Teach ▸ Show code: the vertex and fragment shaders of the current scene
// as File ▸ Export as WebGL page… writes them, read-only, with Copy.

#include "ui/teach_panels.hpp"
#include "ui/teach_state.hpp"

#include <string>

namespace lightlab {

/// What Show code shows.
struct ShaderCode {
  const std::string* vertex = nullptr;
  const std::string* fragment = nullptr;
  std::string error;  ///< why there are none (a template missing), else empty
};

/// Which shader the window's Copy buttons asked for this frame.
enum class ShaderCopy { None, Vertex, Fragment };

/// The lines of `text`: a last line without a line break counts, an empty text has none.
int lineCount(const std::string& text);

/// The window, while teach.codeOpen (its × and the mirror's Close clear it).
/// Placed as the other Teach windows (placeToolWindow), but only over the
/// view; each shader in a box of code (widgets::codeText: a read-only text
/// area of the page's mirror, so a screen reader reads it line by line), as
/// wide as its longest line up to half the view, longer lines wrapped, both
/// boxes within the view's height.
ShaderCopy showCodeWindow(const ShaderCode& code, TeachState& teach, const ToolWindowArea& area);

}  // namespace lightlab
