#include "ui/presentation.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include <cmath>
#include <cstdio>

namespace lightlab::presentation {

float uiScale(const PresentationSettings& p) {
  return p.on ? nearestScale(p.scale) : 1.0f;
}

float nearestScale(float scale) {
  float best = kScales[0];
  for (float s : kScales) {
    if (std::fabs(s - scale) < std::fabs(best - scale)) {
      best = s;
    }
  }
  return best;
}

bool menuItems(PresentationSettings& p) {
  const PresentationSettings before = p;
  if (widgets::menuItem(trLabel("Presentation mode"), "F9", p.on)) {
    p.on = !p.on;
  }
  for (float s : kScales) {
    char label[32];
    std::snprintf(label, sizeof label, "    UI scale ×%g", static_cast<double>(s));
    if (widgets::menuItem(label, nullptr, nearestScale(p.scale) == s, p.on)) {
      p.scale = s;
    }
  }
  return p != before;
}

}  // namespace lightlab::presentation
