#pragma once

#include "ui/ui_state.hpp"

#include <string>

namespace lightlab {

/// A quiet line in the 3D view's top right corner, in the notices' colours
/// but without their box, saying that what is drawn is not the full mesh
/// ("simplified while moving: 80 k of 1 M triangles"), so a lecturer is
/// never fooled by the copy drawn during a drag.
void detailNote(const ViewRect& view, const std::string& text);

}  // namespace lightlab
