#include "ui/imgui_layer.hpp"

#include "io/atomic_file.hpp"
#include "labels/label_painter.hpp"
#include "ui/accessible_controls.hpp"
#include "ui/font_lookup.hpp"
#include "ui/theme.hpp"
#include "window/window.hpp"

#include "lightlab/translation.hpp"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>  // ImTextCharFromUtf8

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <utility>

namespace lightlab {

namespace {

// DejaVu Sans (labelFontPath(), Debian's fonts-dejavu-core): readable on a
// projector and it has the Greek letters and symbols the equation uses, and
// screenshots paint their labels with it too. ImGui's own pixel font is the
// fallback when it is missing.
constexpr float kFontPixels = 16.0f;

const ImWchar* glyphRanges() {
  static const ImWchar ranges[] = {
      0x0020, 0x00FF,  // Basic Latin, Latin-1 (·, ², ×)
      0x0370, 0x03FF,  // Greek (α, ψ, φ, θ, Σ)
      0x1D40, 0x1D40,  // modifier capital T: (M⁻¹)ᵀ
      0x2010, 0x2044,  // dashes, quotes, bullet, ellipsis, prime ′
      0x2070, 0x209F,  // superscripts and subscripts: ⁻¹, ²
      0x2190, 0x21FF,  // arrows
      0x2200, 0x22FF,  // maths operators (−, ≤, ≥, ∑)
      0x25A0, 0x25FF,  // geometric shapes: the menus' ▸ (Scenes ▸ Exercises)
      0,
  };
  return ranges;
}

// `c` is in one of `ranges` (pairs of first and last, 0 at the end).
bool inRanges(const ImWchar* ranges, unsigned int c) {
  for (; ranges[0]; ranges += 2) {
    if (c >= ranges[0] && c <= ranges[1]) {
      return true;
    }
  }
  return false;
}

void applyStyle(float scale, Theme theme) {
  ImGuiStyle style;
  style.WindowRounding = 6.0f;
  style.ChildRounding = 4.0f;
  style.FrameRounding = 4.0f;
  style.PopupRounding = 4.0f;
  style.GrabRounding = 3.0f;
  style.TabRounding = 4.0f;
  style.ScrollbarRounding = 6.0f;
  style.WindowBorderSize = 1.0f;
  style.FramePadding = ImVec2(6.0f, 4.0f);
  style.ItemSpacing = ImVec2(8.0f, 5.0f);
  style.WindowPadding = ImVec2(10.0f, 10.0f);
  style.GrabMinSize = 12.0f;
  theme::apply(style, theme);
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
  theme::makeCurrent(theme);
}

}  // namespace

ImGuiLayer::~ImGuiLayer() {
  shutdown();
}

bool ImGuiLayer::init(Window& window, const std::filesystem::path& iniPath, float contentScale, std::string* error) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  m_window = &window;
  ImGuiIO& io = ImGui::GetIO();
  m_iniPath = iniPath.string();
  // ImGui neither reads nor writes the file itself: saveLayout() does.
  io.IniFilename = nullptr;
  if (!m_iniPath.empty()) {
    std::ifstream in(iniPath, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!text.empty()) {
      ImGui::LoadIniSettingsFromMemory(text.data(), text.size());
    }
  }
  io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
  // A blinking cursor would need a frame every half second: the loop sleeps instead.
  io.ConfigInputTextCursorBlink = false;
  io.ConfigWindowsMoveFromTitleBarOnly = true;
  if (!window.initImGui()) {
    *error = "Dear ImGui's GLFW backend failed to start";
    ImGui::DestroyContext();
    return false;
  }
#ifdef __EMSCRIPTEN__
  constexpr const char* kGlslVersion = "#version 300 es";  // WebGL2
#else
  constexpr const char* kGlslVersion = "#version 330 core";
#endif
  if (!ImGui_ImplOpenGL3_Init(kGlslVersion)) {
    *error = "Dear ImGui's OpenGL 3 backend failed to start";
    window.shutdownImGui();
    ImGui::DestroyContext();
    return false;
  }
  m_active = true;
  m_scale = contentScale;
  buildFonts(contentScale * m_uiScale);
  return true;
}

void ImGuiLayer::buildFonts(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig config;
  config.OversampleH = 2;
  config.OversampleV = 2;
  std::error_code ec;
  ImFont* font = nullptr;
  if (std::filesystem::exists(labelFontPath(), ec)) {
    font = io.Fonts->AddFontFromFileTTF(labelFontPath().c_str(), kFontPixels * scale, &config, glyphRanges());
  }
  if (!font) {
    ImFontConfig fallback;
    fallback.SizePixels = 13.0f * scale;
    io.Fonts->AddFontDefault(&fallback);
  }
  mergeLanguageGlyphs(kFontPixels * scale);
  applyStyle(scale, m_theme);
}

// The current language's characters that DejaVu Sans lacks (Chinese), from
// the font the system has for them, merged into the one font: only the
// characters the catalog uses, not the whole face (Noto Sans CJK has 65 000
// glyphs; a catalog a few hundred).
void ImGuiLayer::mergeLanguageGlyphs(float pixels) {
  ImFontGlyphRangesBuilder builder;
  std::string missing;  // those characters, for fontconfig
  // Adds the characters of `text` DejaVu's ranges leave out (ImWchar: 16
  // bits; not a line break, which no font draws and for which fontconfig
  // then finds no font at all); true when there were some.
  const auto addMissing = [&](const std::string& text) {
    const std::size_t before = missing.size();
    for (std::size_t i = 0; i < text.size();) {
      unsigned int c = 0;
      const int length = ImTextCharFromUtf8(&c, text.c_str() + i, text.c_str() + text.size());
      if (length <= 0) {
        break;
      }
      if (c >= 0x20 && c <= 0xFFFF && !inRanges(glyphRanges(), c)) {
        builder.AddChar(static_cast<ImWchar>(c));
        missing.append(text, i, static_cast<std::size_t>(length));
      }
      i += static_cast<std::size_t>(length);
    }
    return missing.size() > before;
  };
  // The face fontconfig is asked for is the current language's; in one
  // whose own text DejaVu draws (English, Spanish, German), the language
  // whose name needs it: every language's name is merged too, since View ▸
  // Language shows them in any language (a student who cannot read this
  // one finds "简体中文" there).
  std::string script = i18n::currentLanguage();
  const bool ownNeedsFace = addMissing(i18n::currentLanguageText());
  for (const i18n::Language& language : i18n::languages()) {
    if (addMissing(language.name) && !ownNeedsFace) {
      script = language.code;
    }
  }
  m_languageGlyphs.clear();
  builder.BuildRanges(&m_languageGlyphs);
  if (m_languageGlyphs.size() <= 1) {
    return;  // nothing beyond Latin: DejaVu's ranges have it
  }
  const auto face = fontFor(missing, script);
  if (!face) {
    if (!std::exchange(m_missingGlyphsSaid, true)) {
      std::cerr << "lightlab: no font has the characters of " << i18n::currentLanguage()
                << " (Chinese needs fonts-noto-cjk); they show as ?\n";
    }
    return;
  }
  ImFontConfig merge;
  merge.MergeMode = true;
  merge.FontNo = face->index;
  merge.OversampleH = 1;  // CJK glyphs are dense: oversampling only makes the atlas bigger
  merge.OversampleV = 1;
  // Dear ImGui sizes a face by its ascent to descent, which in Noto Sans CJK
  // (1.44 em) is taller than in DejaVu Sans (1.16 em): at the same size the
  // ideographs came out a fifth smaller than the Latin beside them.
  constexpr float kEmMatch = 1.44f / 1.16f;
  ImGui::GetIO().Fonts->AddFontFromFileTTF(face->file.c_str(), pixels * kEmMatch, &merge, m_languageGlyphs.Data);
}

void ImGuiLayer::languageChanged() {
  m_pendingRebuild = m_active;
}

void ImGuiLayer::setContentScale(float contentScale) {
  if (contentScale > 0.0f && contentScale != m_scale) {
    m_scale = contentScale;
    m_pendingRebuild = true;  // between frames: the atlas must not change mid-frame
  }
}

void ImGuiLayer::setAppearance(float uiScale, Theme theme) {
  if (uiScale > 0.0f && (uiScale != m_uiScale || theme != m_theme)) {
    m_uiScale = uiScale;
    m_theme = theme;
    m_pendingRebuild = m_active;  // before init(), init builds them
  }
}

void ImGuiLayer::beginFrame() {
  if (m_pendingRebuild) {
    m_pendingRebuild = false;
    buildFonts(m_scale * m_uiScale);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
  ImGui_ImplOpenGL3_NewFrame();
  m_window->newImGuiFrame();
  ImGui::NewFrame();
  accessible::beginFrame();
}

void ImGuiLayer::endFrame() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

bool ImGuiLayer::wantsMouse() const {
  return ImGui::GetIO().WantCaptureMouse;
}

bool ImGuiLayer::wantsTextInput() const {
  return ImGui::GetIO().WantTextInput;
}

bool ImGuiLayer::saveLayout(bool force, std::string* error) {
  if (!m_active || m_iniPath.empty()) {
    return false;
  }
  ImGuiIO& io = ImGui::GetIO();
  if (!force && !io.WantSaveIniSettings) {
    return false;
  }
  io.WantSaveIniSettings = false;
  std::size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  if (auto problem = writeFileAtomically(m_iniPath, [&](std::FILE* out) -> std::optional<std::string> {
        if (size > 0 && std::fwrite(text, 1, size, out) != size) {
          return "cannot write";
        }
        return std::nullopt;
      })) {
    *error = *problem;
  }
  return true;
}

void ImGuiLayer::shutdown() {
  if (!m_active) {
    return;
  }
  m_active = false;
  ImGui_ImplOpenGL3_Shutdown();
  m_window->shutdownImGui();
  ImGui::DestroyContext();
}

}  // namespace lightlab
