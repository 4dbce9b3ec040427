#pragma once

#include "lightlab/scene.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace lightlab {

/// What the view shows, in words, for a screen reader (core's
/// describeScene): the canvas's description on the web page, and what its
/// polite live region announces. It follows the scene as drawn, but only
/// once a change has settled: a drag of α is one announcement when the
/// mouse stops, not one a frame.
class ViewDescription {
 public:
  /// How long the scene must stay as it is before it is described again.
  static constexpr double kSettleSeconds = 0.6;

  /// The scene as the view draws it (its camera the drawn one, framed),
  /// once a loop turn; `aspect` the view's width / height.
  /// `viewNote`: what the view adds to the scene, in words (a split or a
  /// difference view), said after the scene's description.
  void observe(const Scene& scene, float aspect, double now, std::string_view viewNote = {});
  /// Seconds until take() has a description to give (0: now); negative
  /// when nothing waits.
  double secondsToDue(double now) const;
  /// The new description, once the scene has settled and when its words
  /// changed; nullopt otherwise.
  std::optional<std::string> take(double now);
  /// The last description given (empty before the first).
  const std::string& text() const { return m_text; }

 private:
  std::optional<Scene> m_seen;
  float m_aspect = 0.0f;
  std::string m_note;
  double m_changedAt = 0.0;
  bool m_due = false;
  std::string m_text;
};

}  // namespace lightlab
