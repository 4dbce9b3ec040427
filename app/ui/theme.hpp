#pragma once

#include <optional>
#include <string_view>

struct ImGuiStyle;

namespace lightlab {

/// The panels' colours, chosen in View ▸ Theme and kept in the viewer's
/// settings. Independent of presentation mode, which only scales. The 3D
/// view is never themed: its pixels are the scene's (and compared with the
/// CPU reference).
///
/// Each theme keeps text at 4.5:1 or more against every background it is
/// drawn on, and the boundary of every control (a slider's frame, a box, a
/// button) at 3:1 or more against the panel (WCAG 2.1 1.4.3 and 1.4.11):
/// tests/viewer/theme_test.cpp computes the ratios from these colours, and
/// tests/e2e/theme_contrast_e2e.py measures them on screenshots.
enum class Theme {
  Dark,          ///< light text on dark grey-blue panels: the default
  Projector,     ///< dark text on light panels, as PhET's projector mode: a
                 ///< washed-out projector in a lit room shows dark on light best
  HighContrast,  ///< white on black, yellow for what is active
};

inline constexpr Theme kThemes[] = {Theme::Dark, Theme::Projector, Theme::HighContrast};

namespace theme {

/// The settings file's word: "dark", "projector", "high-contrast".
std::string_view key(Theme t);
/// The word back; nullopt for any other.
std::optional<Theme> fromKey(std::string_view key);
/// The menu's name: "Dark", "Projector (light)", "High contrast".
std::string_view name(Theme t);
/// The menu item's tooltip: what the theme is for.
const char* description(Theme t);

/// `t`'s colours, and the frame borders that give controls their boundary,
/// into `style` (sizes and scale are the caller's).
void apply(ImGuiStyle& style, Theme t);

/// Makes `t` the theme colours() (theme_colours.hpp) returns for the current
/// ImGui context. ImGuiLayer calls it when it applies the style.
void makeCurrent(Theme t);
/// The theme given to the current ImGui context by makeCurrent (Dark before).
Theme current();

/// View ▸ Theme ▸ with one item per theme, the chosen one checked. Returns
/// true when the choice changed.
bool menu(Theme& t);

}  // namespace theme

}  // namespace lightlab
