#include "viewer/detail_choice.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <cstdio>

namespace lightlab {

void DetailChoice::observe(bool interacting, double now) {
  m_interacting = interacting;
  if (interacting) {
    m_lastInteraction = now;
  }
}

MeshDetail DetailChoice::detailFor(Purpose purpose, double now) const {
  if (purpose != Purpose::View || m_lastInteraction < 0.0) {
    return MeshDetail::Full;
  }
  if (m_interacting || now - m_lastInteraction < kHoldSeconds) {
    return MeshDetail::Simplified;
  }
  return MeshDetail::Full;
}

double DetailChoice::secondsToFullDetail(double now) const {
  if (m_interacting || !m_simplifiedShown) {
    return -1.0;
  }
  const double left = m_lastInteraction + kHoldSeconds - now;
  return left > 0.0 ? left : 0.0;
}

namespace {

std::string roughCount(std::size_t n) {
  char text[32];
  if (n >= 1'000'000) {
    std::snprintf(text, sizeof text, "%.1f M", static_cast<double>(n) / 1e6);
    std::string s(text);
    if (const auto zero = s.find(".0 "); zero != std::string::npos) {
      s.erase(zero, 2);  // "1.0 M" reads "1 M"
    }
    return s;
  }
  if (n >= 1'000) {
    std::snprintf(text, sizeof text, "%zu k", (n + 500) / 1000);
    return text;
  }
  return std::to_string(n);
}

}  // namespace

std::string simplifiedNoteText(const TriangleCounts& counts) {
  // TRANSLATORS: the view's corner while a large model is moved; the counts read "120 k", "1.2 M".
  return formatted(i18n::tr("simplified while moving: %s of %s triangles"), roughCount(counts.drawn).c_str(),
                   roughCount(counts.full).c_str());
}

}  // namespace lightlab
