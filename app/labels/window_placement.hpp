#pragma once

// Where a window over the 3D view goes so that it hides no object: plain
// rectangles in, a rectangle out. The Teach windows (ui/teach_panels.hpp)
// are placed by it; no ImGui here, so the tests check the rule itself.

#include <algorithm>
#include <tuple>
#include <vector>

namespace lightlab {

/// A rectangle by its corners, in window pixels (y down).
struct ScreenRect {
  float x0 = 0.0f, y0 = 0.0f, x1 = 0.0f, y1 = 0.0f;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

/// The area two rectangles share (0 when they do not meet).
inline float overlapArea(const ScreenRect& a, const ScreenRect& b) {
  const float w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0);
  const float h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  return w > 0.0f && h > 0.0f ? w * h : 0.0f;
}

struct WindowPlacementInput {
  ScreenRect screen;               ///< the whole window the panels live in
  ScreenRect view;                 ///< the 3D view inside it (the sidebar to its left)
  ScreenRect objects;              ///< what the objects cover on screen; empty: none
  float reservedTop = 0.0f;        ///< kept free at the view's top (captions)
  float margin = 8.0f;             ///< between the window and the edges, objects and other windows
  std::vector<ScreenRect> others;  ///< windows already open
  /// The text over the view (view_labels' boxes): covered no more than the
  /// objects are.
  std::vector<ScreenRect> labels;
};

/// The place for a `width` × `height` window: it never covers an object
/// or a label when some place avoids them, then covers no other window, then stays
/// inside the view (rather than over the sidebar), then is as far right
/// and as high as it can be: so beside the objects against the view's
/// right edge when there is room, stacked under the windows already there,
/// else in the view's left strip, else beside the objects over the sidebar.
/// When every place covers an object, the one that covers least. Always
/// inside `screen` by the margin (a window taller than it is placed at its
/// top).
inline ScreenRect placeWindow(const WindowPlacementInput& in, float width, float height) {
  const float m = in.margin;
  const float top = std::max(in.screen.y0, in.view.y0 + in.reservedTop) + m;
  std::vector<float> xs = {in.view.x1 - m - width, in.view.x0 + m, in.screen.x0 + m};
  std::vector<float> ys = {top};
  if (!in.objects.empty()) {
    xs.push_back(in.objects.x1 + m);
    xs.push_back(in.objects.x0 - m - width);
    ys.push_back(in.objects.y1 + m);
    ys.push_back(in.objects.y0 - m - height);
  }
  for (const ScreenRect& o : in.others) {
    xs.push_back(o.x0 - m - width);
    xs.push_back(o.x1 + m);
    ys.push_back(o.y1 + m);
  }
  for (const ScreenRect& l : in.labels) {
    ys.push_back(l.y1 + m);
    ys.push_back(l.y0 - m - height);
  }
  using Cost = std::tuple<float, float, float, float, float>;
  bool found = false;
  Cost best{};
  ScreenRect chosen{};
  for (float x : xs) {
    x = std::clamp(x, in.screen.x0 + m, std::max(in.screen.x0 + m, in.screen.x1 - m - width));
    for (float y : ys) {
      y = std::clamp(y, std::min(top, in.screen.y1 - m - height), std::max(in.screen.y0, in.screen.y1 - m - height));
      const ScreenRect r{x, y, x + width, y + height};
      // Each with the margin, so "not covering" also means "not touching".
      const ScreenRect grown{r.x0 - m + 1.0f, r.y0 - m + 1.0f, r.x1 + m - 1.0f, r.y1 + m - 1.0f};
      float others = 0.0f;
      for (const ScreenRect& o : in.others) {
        others += overlapArea(grown, o);
      }
      const ScreenRect sidebar{in.screen.x0, in.view.y0, in.view.x0, in.screen.y1};
      float hidden = in.objects.empty() ? 0.0f : overlapArea(grown, in.objects);
      for (const ScreenRect& l : in.labels) {
        hidden += overlapArea(grown, l);
      }
      const Cost cost{hidden, others, overlapArea(r, sidebar), -x, y};
      if (!found || cost < best) {
        found = true;
        best = cost;
        chosen = r;
      }
    }
  }
  return chosen;
}

}  // namespace lightlab
