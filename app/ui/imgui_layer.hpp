#pragma once

#include "ui/theme.hpp"

#include <imgui.h>  // ImVector, ImWchar: the glyph ranges the atlas keeps

#include <filesystem>
#include <optional>
#include <string>

namespace lightlab {

class Window;

/// Dear ImGui's context, style, fonts and OpenGL 3 renderer backend. The
/// platform half (GLFW) is the Window's. Needs the window's GL context current.
class ImGuiLayer {
 public:
  ImGuiLayer() = default;
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Creates the context with the window layout read from imgui.ini at
  /// `iniPath` (empty: none is kept), hooks up `window`, and builds fonts
  /// for the monitor's `contentScale`.
  bool init(Window& window, const std::filesystem::path& iniPath, float contentScale, std::string* error);
  void shutdown();

  /// Writes imgui.ini (through io/atomic_file, as every file LightLab
  /// writes; ImGui's own writer could leave half a file) when ImGui says the
  /// layout changed a few seconds ago, or always when `force`. Returns
  /// whether it wrote, with `*error` naming the file when that failed.
  bool saveLayout(bool force, std::string* error);

  /// Rebuilds fonts and sizes after the window moved to a monitor of another scale.
  void setContentScale(float contentScale);
  /// Presentation mode's `uiScale` on top of the content scale (the font
  /// atlas is rebuilt at the scaled size, so text stays sharp) and the
  /// colour theme. Applied between frames.
  void setAppearance(float uiScale, Theme theme);
  /// The language changed: the atlas gets its glyphs (Chinese) before the next frame.
  void languageChanged();

  void beginFrame();
  /// Ends the frame and draws it into the bound framebuffer.
  void endFrame();

  /// Whether ImGui wants the mouse / keyboard (a panel is under the mouse,
  /// a text field is being typed in).
  bool wantsMouse() const;
  bool wantsTextInput() const;

 private:
  void buildFonts(float scale);
  void mergeLanguageGlyphs(float pixels);
  Window* m_window = nullptr;
  std::string m_iniPath;  // ImGui keeps the pointer: it must outlive the context
  bool m_active = false;
  bool m_pendingRebuild = false;
  float m_scale = 1.0f;
  ImVector<ImWchar> m_languageGlyphs;  // the atlas keeps the pointer until it is built again
  bool m_missingGlyphsSaid = false;
  float m_uiScale = 1.0f;
  Theme m_theme = Theme::Dark;
};

}  // namespace lightlab
