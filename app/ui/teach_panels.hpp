#pragma once

// The Teach menu's windows: shininess explorer, vector probe, normal-matrix
// lesson, comparisons; and the labels drawn over the 3D view. Each edits a
// plain core Scene and the TeachState; none touches GL.

#include "render/teach_overlays.hpp"
#include "ui/teach_state.hpp"
#include "ui/ui_state.hpp"

#include "labels/view_labels.hpp"
#include "lightlab/scene.hpp"

#include <vector>

namespace lightlab {

// The normal-matrix lesson's colours: kCorrectNormalColour, kWrongNormalColour (render/teach_overlays.hpp).

/// The "Teach" menu of the main menu bar.
void teachMenu(TeachState& teach);

/// Where the Teach windows may open, in window coordinates (y down).
struct ToolWindowArea {
  ViewRect view;                 ///< the 3D view
  ViewRect objects;              ///< the box the objects cover on screen; width 0: none in view
  float reservedTop = 0;         ///< kept clear at the view's top (the split view's captions)
  std::vector<ViewRect> labels;  ///< the labels' boxes (viewLabelBoxes), not to be covered either
};

/// Each Teach window opens sized to its content (at most the view's height,
/// scrolling beyond) and, when it appears, is placed where it covers no
/// object and no other Teach window: against the view's right edge if there
/// is room beside the objects, else in the view's left strip, else beside
/// the objects over the sidebar; only when none of these is free does it
/// take the place that covers the least of the objects. Moved by hand, it
/// stays where it is put until it is closed.
///
/// Plots of (r·v)^α and (n·h)^e against angle and the lobe in polar form.
/// Returns true when the scene changed (its α slider).
bool shininessExplorerWindow(Scene& scene, UiState& ui, TeachState& teach, const ToolWindowArea& area);

/// The probe's read-out: the equation with the numbers at the point.
void probeWindow(const Scene& scene, TeachState& teach, const ToolWindowArea& area);
/// The same read-out as a tooltip at the mouse, for the point under it.
void hoverTooltip(const Scene& scene, const TeachState& teach);

bool normalMatrixWindow(Scene& scene, UiState& ui, TeachState& teach, const ToolWindowArea& area);
bool comparisonWindow(Scene& scene, UiState& ui, TeachState& teach, const ToolWindowArea& area);

/// Before ImGui::Begin of the Teach window `name`: on the frame it appears,
/// its place as ToolWindowArea says (`estimate`: its size in pixels the
/// first time it opens, before ImGui has measured it); every frame, its
/// size limits. Returns the flags to open it with (sized to its content).
/// `overSidebar` false: inside the view only (covering the objects least
/// where it cannot avoid them), for a window that follows the sidebar's edits.
int placeToolWindow(const char* name, const ToolWindowArea& area, float estimateWidth, float estimateHeight,
                    bool overSidebar = true);

/// Where the 3D view is and how it is drawn, for text over it.
struct ViewOverlay {
  ViewRect rect;  ///< window coordinates
  Camera camera;  ///< as drawn
};

/// The labels the view shows now (α per object of a sweep, the probe's arrow
/// names and angles, the split view's captions), laid out for a `viewport`
/// drawn with `camera`: what viewLabels draws and screenshots paint.
std::vector<ViewLabel> viewLabelsFor(const Scene& scene, const UiState& ui, const TeachState& teach,
                                     const Camera& camera, Viewport viewport, float textHeight);
/// The labels' text height on screen (1.4× the UI font, so it scales with
/// presentation mode).
float viewLabelHeight();

/// The boxes of the labels viewLabels draws, in window coordinates.
std::vector<ViewRect> viewLabelBoxes(const Scene& scene, const UiState& ui, const TeachState& teach,
                                     const ViewOverlay& view);

/// Labels over the view (viewLabelsFor), and the split view's draggable
/// divider.
void viewLabels(const Scene& scene, const UiState& ui, TeachState& teach, const ViewOverlay& view);

}  // namespace lightlab
