#pragma once

#include "lightlab/scene.hpp"
#include "ui/ui_state.hpp"

#include <functional>

namespace lightlab {

/// What the mouse does in the 3D view: left drag orbits, Shift+left or
/// middle drag pans, the wheel zooms, and dragging a light's marker moves
/// the light. Reads Dear ImGui's mouse state (so a panel under the mouse
/// keeps it) and edits the scene's camera and lights.
class ViewNavigation {
 public:
  /// Once a frame, after the panels. `view` is the 3D view in window
  /// coordinates; `drawnCamera` is the camera as drawn (a framed camera is
  /// fixed on the first interaction). Returns true when the scene changed.
  bool handleMouse(Scene& scene, UiState& ui, const ViewRect& view, bool lightMarkersShown, bool panelsWantMouse,
                   const std::function<Camera()>& drawnCamera);

  /// Any drag in progress (the loop keeps drawing).
  bool dragging() const { return m_drag != Drag::None; }
  /// A light is being dragged (a slider-like edit: one undo step).
  bool draggingLight() const { return m_drag == Drag::Light; }
  /// An orbit began with this frame's click (the probe places its point on
  /// a click that did not turn into a drag).
  bool orbitStartedThisFrame() const;

 private:
  enum class Drag { None, Orbit, Pan, Light };
  Drag m_drag = Drag::None;
  int m_light = -1;
  float m_depth = 0.0f;
};

}  // namespace lightlab
