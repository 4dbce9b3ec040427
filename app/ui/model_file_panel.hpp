#pragma once

#include "ui/ui_state.hpp"

namespace lightlab {

/// The glTF model of the selected object (ui.model): its file, the loader's
/// notices, and flat / smooth generated normals with the crease angle. Sets
/// actions.modelNormalsChanged when the choice was edited; true then too.
bool modelFilePanel(UiState& ui, UiActions& actions);

}  // namespace lightlab
