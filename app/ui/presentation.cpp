#include "ui/presentation.hpp"
#include "ui/translated_label.hpp"
#include "ui/widgets.hpp"

#include "lightlab/translation.hpp"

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
    char shown[64];
    std::snprintf(shown, sizeof shown, i18n::tr("UI scale ×%g"), static_cast<double>(s));
    char label[128];
    // Indented under Presentation mode; ###: the item's ID is the English's in every language.
    std::snprintf(label, sizeof label, "    %s###    UI scale ×%g", shown, static_cast<double>(s));
    if (widgets::menuItem(label, nullptr, nearestScale(p.scale) == s, p.on)) {
      p.scale = s;
    }
  }
  return p != before;
}

}  // namespace lightlab::presentation
