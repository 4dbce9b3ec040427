#include "viewer/view_description.hpp"

#include "lightlab/scene_description.hpp"

#include <algorithm>

namespace lightlab {

void ViewDescription::observe(const Scene& scene, float aspect, double now, std::string_view viewNote) {
  if (m_seen && *m_seen == scene && m_aspect == aspect && m_note == viewNote) {
    return;
  }
  m_seen = scene;
  m_aspect = aspect;
  m_note = viewNote;
  m_changedAt = now;
  m_due = true;
}

double ViewDescription::secondsToDue(double now) const {
  return m_due ? std::max(0.0, m_changedAt + kSettleSeconds - now) : -1.0;
}

std::optional<std::string> ViewDescription::take(double now) {
  if (!m_due || now < m_changedAt + kSettleSeconds) {
    return std::nullopt;
  }
  m_due = false;
  // A few milliseconds (core/src/scene_description.cpp): once a change settles, never a frame.
  std::string text = describeScene(*m_seen, m_aspect).text;
  if (!m_note.empty()) {
    text += ". " + m_note;
  }
  if (text == m_text) {
    return std::nullopt;
  }
  m_text = std::move(text);
  return m_text;
}

}  // namespace lightlab
