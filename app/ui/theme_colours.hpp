#pragma once

#include "ui/theme.hpp"

#include <imgui.h>

namespace lightlab {

/// The colours LightLab draws itself beside Dear ImGui's style: text whose
/// colour carries a meaning, the notices, the shininess explorer's plots and
/// the probe's legend. Panels take them from here rather than writing RGB
/// values, so each stays readable on its theme's panels: text at 4.5:1 or
/// more against the window background (WindowBg), plot lines and bands at
/// 3:1 (tests/viewer/theme_test.cpp checks them all).
///
/// What is drawn over the 3D view keeps its own black backing box or shadow
/// (the challenge's captions, the view's labels, the detail note) and is not
/// themed: the scene, not the theme, is behind it.
struct ThemeColours {
  ImVec4 errorText;      ///< "Does not compile", a failed case, a singular M, a file error
  ImVec4 warningText;    ///< a note to heed: "Checking…", normals generated, per-vertex shading
  ImVec4 successText;    ///< a pass, "Matched!", a uniform scale
  ImVec4 markedNumber;   ///< a number singled out in a matrix (the w = 1 column)
  ImVec4 correctNormal;  ///< the normal-matrix captions, in the hue of the view's arrows
  ImVec4 wrongNormal;
  ImVec4 errorLineBg;      ///< the exercise editor's line with an error (over FrameBg)
  ImVec4 errorLineNumber;  ///< its number in the gutter (over FrameBg)
  ImVec4 noticeErrorBg;    ///< an error notice's window (text: ImGuiCol_Text)
  ImVec4 noticeErrorBorder;
  ImVec4 noticeErrorText;  ///< its "Error" heading
  ImVec4 noticeInfoBg;     ///< an information notice's window
  ImVec4 noticeInfoBorder;
  /// The shininess explorer's curves, on the window background.
  ImVec4 plotPhong;
  ImVec4 plotBlinnSame;
  ImVec4 plotMatched;
  ImVec4 plotBroad;
  ImVec4 plotMetals;
  ImVec4 plotHalfWidth;  ///< the φ½ marker and its text
  ImVec4 plotGrid;       ///< grid lines (decoration: no ratio asked)
  ImVec4 plotGridHalf;   ///< the 0.5 line
  ImVec4 plotAxis;       ///< the axes and their numbers (text: 4.5:1)
  /// The α slider's bands along its frame (widgets::logSlider) and their legend boxes.
  ImVec4 bandBroad;
  ImVec4 bandMetals;
  /// The probe's vectors as text and as the explorer's arrows; the 3D view's
  /// arrows keep render/teach_overlays' colours, of the same hues.
  ImVec4 vectorN;
  ImVec4 vectorL;
  ImVec4 vectorV;
  ImVec4 vectorR;
  ImVec4 vectorH;
};

namespace theme {

const ThemeColours& colours(Theme t);
/// The colours of the current ImGui context's theme (theme::current()).
const ThemeColours& colours();
/// As ImGui's draw lists take them.
inline ImU32 u32(const ImVec4& c) {
  return ImGui::ColorConvertFloat4ToU32(c);
}

}  // namespace theme

}  // namespace lightlab
