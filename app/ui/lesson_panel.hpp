#pragma once

#include "ui/ui_state.hpp"

namespace lightlab {

// The open lesson on screen: a bar across the top of the view with the step
// number and title ("3 / 11  The halfway vector"), the arrows, the Notes
// switch and the Steps menu (the list to jump to; adding, updating, moving,
// deleting steps; saving), and the lecturer's notes along the bottom. Both
// take their room from the view rather than covering it, so the object and
// its labels are never under them.

/// The bar at the top of `area` (window pixels); returns its height.
float lessonBar(UiState& ui, UiActions& actions, const ViewRect& area);

/// The notes at the bottom of `area`, when shown; returns their height
/// (0 when hidden). At most a third of the area; longer notes scroll.
float lessonNotes(UiState& ui, UiActions& actions, const ViewRect& area);

}  // namespace lightlab
