#pragma once

namespace lightlab {

/// Presentation mode, for a lecture on a projector: every panel larger (the
/// font atlas rebuilt from DejaVu Sans at the scaled size, not a stretched
/// bitmap); ×2 is WCAG's 200 % text. Tab hides the panels as always. The
/// colours are the theme's (ui/theme.hpp), chosen apart from this. Kept in
/// the viewer's settings.
struct PresentationSettings {
  bool on = false;
  float scale = 1.5f;  ///< ×1.5 or ×2 while on
  friend bool operator==(const PresentationSettings&, const PresentationSettings&) = default;
};

namespace presentation {
inline constexpr float kScales[] = {1.5f, 2.0f};

/// The factor on top of the monitor's content scale: 1 when off.
float uiScale(const PresentationSettings& p);
/// The allowed scale nearest to `scale` (for settings read from a file).
float nearestScale(float scale);

/// The View menu's presentation entries (Presentation mode F9, the scale).
/// Returns true when something changed.
bool menuItems(PresentationSettings& p);
}  // namespace presentation

}  // namespace lightlab
