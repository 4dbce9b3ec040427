#pragma once

#include "ui/ui_state.hpp"

#include "lightlab/scene.hpp"

namespace lightlab {

// The Dear ImGui panels. Each edits a plain core Scene (and UiState) and
// returns true when the scene changed; requests that need files, GL or the
// window go into UiActions for the viewer to carry out. Every edit keeps the
// scene valid by the contract (no zero scale, no zero axis, attenuation not
// all zero, 1 to 8 lights), so it can always be saved and loaded again.

bool objectPanel(Scene& scene, UiState& ui);
bool materialPanel(Scene& scene, UiState& ui);
bool modelPanel(Scene& scene, UiState& ui);
bool lightsPanel(Scene& scene, UiState& ui);
bool cameraPanel(Scene& scene, UiState& ui, UiActions& actions);
void screenshotPanel(UiState& ui, UiActions& actions, int viewWidth, int viewHeight);

/// The menu bar along the top; returns its height in pixels.
float mainMenuBar(UiState& ui, UiActions& actions, bool fullScreen);

/// The left column with the panels, under the menu bar; returns its width.
/// `changed` is set when a panel changed the scene.
float sidebar(Scene& scene, UiState& ui, UiActions& actions, float top, int viewWidth, int viewHeight, bool* changed);

/// The list of shortcuts (F1), and About.
void helpWindow(UiState& ui);
void aboutWindow(UiState& ui);

// The lighting model switch and "match highlight size", shared by the Model
// panel and the tests of their rules.
void setLightingModel(Scene& scene, UiState& ui, LightingModel model);
void setMatchHighlight(Scene& scene, UiState& ui, bool on);
/// Sets the α the user means for object `index`: in Blinn-Phong with
/// matching on, the scene gets e'(α); otherwise α itself.
void setPhongShininess(Scene& scene, UiState& ui, std::size_t index, float alpha);
/// The α the user sees for object `index` (the Phong exponent when matched).
float phongShininess(const Scene& scene, const UiState& ui, std::size_t index);
/// Resets what UiState keeps about a scene (selection, matching) after a load.
void resetSceneUiState(UiState& ui);

}  // namespace lightlab
