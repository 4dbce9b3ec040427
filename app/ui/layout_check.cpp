#include "ui/layout_check.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // ImTextCharFromUtf8

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lightlab {

namespace {

constexpr float kRounding = 0.5f;

const char* roleName(accessible::Role role) {
  using accessible::Role;
  switch (role) {
    case Role::Section: return "section";
    case Role::Button: return "button";
    case Role::Checkbox: return "checkbox";
    case Role::Radio: return "radio button";
    case Role::Slider: return "slider";
    case Role::Number: return "number field";
    case Role::Heading: return "heading";
    case Role::Text: return "text";
    case Role::Menu: return "menu";
    case Role::MenuItem: return "menu item";
    case Role::TextField: return "text field";
    case Role::Combo: return "combo box";
  }
  return "control";
}

std::string describe(const accessible::Control& c) {
  constexpr std::size_t kShown = 60;  // of a long text, its beginning is enough to find it
  std::size_t cut = std::min(c.name.size(), kShown);
  while (cut < c.name.size() && (static_cast<unsigned char>(c.name[cut]) & 0xC0u) == 0x80u) {
    --cut;  // not inside a character of several bytes
  }
  const std::string name = cut < c.name.size() ? c.name.substr(0, cut) + "..." : c.name;
  return std::string(roleName(c.role)) + " \"" + name + "\"";
}

std::string pixels(float amount) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f px", std::ceil(amount));
  return text;
}

}  // namespace

std::vector<std::string> layoutProblems(std::span<const accessible::Control> controls) {
  std::vector<std::string> problems;
  for (const accessible::Control& c : controls) {
    const bool shown = c.shownRight > c.shownLeft && c.bottom > c.top;
    if (!shown) {
      continue;  // a control of a collapsed or hidden window: nothing of it is drawn
    }
    // A control wholly past the edge (a row that ran on) is as lost as one
    // cut in two. Up and down a panel scrolls: only across is checked.
    if (c.right > c.shownRight + kRounding) {
      problems.push_back(describe(c) + ": runs " + pixels(c.right - c.shownRight) + " past its window's right edge");
    }
    if (c.left < c.shownLeft - kRounding) {
      problems.push_back(describe(c) + ": starts " + pixels(c.shownLeft - c.left) + " before its window's left edge");
    }
    if (c.labelWidth > c.labelRoom + kRounding && c.labelRoom > 0.0f) {
      problems.push_back(describe(c) + ": its label is " + pixels(c.labelWidth - c.labelRoom) +
                         " wider than its frame");
    }
    if (const std::string missing = glyphsMissingFromFont(c.name); !missing.empty()) {
      problems.push_back(describe(c) + ": characters without a glyph (drawn as '?'): " + missing);
    }
  }
  return problems;
}

std::string glyphsMissingFromFont(std::string_view text) {
  std::string missing;
  if (ImGui::GetCurrentContext() == nullptr || ImGui::GetIO().Fonts->Fonts.Size == 0) {
    return missing;
  }
  const ImFont* font = ImGui::GetIO().Fonts->Fonts[0];
  for (std::size_t i = 0; i < text.size();) {
    unsigned int c = 0;
    const int length = ImTextCharFromUtf8(&c, text.data() + i, text.data() + text.size());
    if (length <= 0) {
      break;
    }
    const std::string_view one = text.substr(i, static_cast<std::size_t>(length));
    const bool drawn = c >= 0x20 && c != 0x7F;
    if (drawn && (c > 0xFFFF || font->FindGlyphNoFallback(static_cast<ImWchar>(c)) == nullptr) &&
        missing.find(one) == std::string::npos) {
      missing += one;
    }
    i += static_cast<std::size_t>(length);
  }
  return missing;
}

}  // namespace lightlab
