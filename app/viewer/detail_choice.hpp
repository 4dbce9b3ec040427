#pragma once

#include "render/mesh_library.hpp"

#include <string>

namespace lightlab {

/// Which detail the viewer draws large meshes at (issue 13): the simplified
/// copies while the user drags the camera, a light or a slider, and the full
/// meshes again kHoldSeconds after the last frame with a drag, so what the
/// user looks at once they stop is never the copy. Pictures that leave the
/// viewer (screenshots, exports) are always full, whatever the view shows.
/// The clock is the caller's (the window's seconds; a test's own numbers).
class DetailChoice {
 public:
  /// How long the copy stays after a drag ends: a click that follows at once
  /// (the next step of a slider) does not pay for a full frame in between.
  /// Kept short so the full mesh, with one full frame drawn (about 0.3 s for
  /// 1M triangles on llvmpipe), is back within half a second.
  static constexpr double kHoldSeconds = 0.15;

  enum class Purpose {
    View,        ///< the 3D view on screen
    Screenshot,  ///< F12, the window's screenshot, the export dialog's frames
  };

  /// Once a frame, before the view is drawn: whether something is being dragged now.
  void observe(bool interacting, double now);

  MeshDetail detailFor(Purpose purpose, double now) const;

  /// What the view's last frame showed: true when a simplified copy was
  /// drawn in it (not merely asked for: a scene without large meshes is
  /// full at either detail).
  void viewDrawn(bool simplifiedShown) { m_simplifiedShown = simplifiedShown; }

  /// Seconds until the view must be drawn again to show the full meshes (the
  /// loop sleeps until then; 0: now); negative when the view is full already
  /// or a drag is going on (which keeps the loop drawing by itself).
  double secondsToFullDetail(double now) const;
  /// secondsToFullDetail(now) is 0: draw a frame now.
  bool fullDetailDue(double now) const { return secondsToFullDetail(now) == 0.0; }

 private:
  bool m_interacting = false;
  bool m_simplifiedShown = false;
  double m_lastInteraction = -1.0;  // negative: never
};

/// The view's note while a copy is drawn: "simplified while moving: 80 k of
/// 1 M triangles" (thousands as k, millions as M with one decimal).
std::string simplifiedNoteText(const TriangleCounts& counts);

}  // namespace lightlab
