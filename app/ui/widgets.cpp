#include "ui/widgets.hpp"

#include "labels/number_text.hpp"
#include "ui/accessible_controls.hpp"
#include "ui/legible_slider.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include <glm/common.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace lightlab::widgets {

namespace {

// A typed-in value, kept within what a scene file may hold.
float keepInFileLimits(float value, const ParameterRange& range) {
  return static_cast<float>(std::clamp(static_cast<double>(value), range.fileMin(), range.fileMax()));
}

// Where ImGui's horizontal slider puts the grab centre for position u in
// [0,1] (imgui_widgets.cpp, SliderBehaviorT: 2 px padding, GrabMinSize grab).
float sliderX(const ImVec2& min, const ImVec2& max, float u) {
  const float padding = 2.0f;
  const float grab = ImGui::GetStyle().GrabMinSize;
  const float usable = (max.x - min.x) - 2.0f * padding - grab;
  return min.x + padding + grab * 0.5f + u * usable;
}

// The digits after the point a printf format such as "%.2f" or "%.1f°"
// shows (ImGui's default of 3 when it names none).
int decimalsOf(const char* format) {
  const char* dot = format ? std::strstr(format, "%.") : nullptr;
  if (!dot) {
    return 3;
  }
  return std::max(0, std::atoi(dot + 2));
}

// The value as the slider shows it: a value that rounds to zero is shown
// as 0.00, not -0.00 (the scene keeps it until the slider moves).
float shownValue(float value, const char* format) {
  return static_cast<float>(displayed(value, decimalsOf(format)));
}

using accessible::Control;
using accessible::Role;

// Whether the items drawn now are disabled (BeginDisabled): a press from the
// mirror is then ignored, as ImGui ignores a click.
bool itemsDisabled() {
  return (GImGui->CurrentItemFlags & ImGuiItemFlags_Disabled) != 0;
}

// ImGui's press of control `key`, or the mirror's.
bool pressedOrAsked(ImGuiID key, bool pressed) {
  const bool asked = accessible::takeActivate(key);
  return pressed || (asked && !itemsDisabled());
}

// The last item's place and state, for the control about to be recorded.
Control lastItem(Role role, std::uint32_t key, std::string name) {
  Control c;
  c.key = key;
  c.role = role;
  c.name = std::move(name);
  const ImVec2 min = ImGui::GetItemRectMin();
  const ImVec2 max = ImGui::GetItemRectMax();
  c.left = min.x;
  c.top = min.y;
  c.right = max.x;
  c.bottom = max.y;
  c.disabled = itemsDisabled();
  c.item = ImGui::GetItemID();
  // What of the screen the window shows: its clip rectangle, within the
  // main viewport (a window may hang off the screen's edge).
  const ImGuiWindow* window = ImGui::GetCurrentWindowRead();
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  c.shownLeft = std::max(window->ClipRect.Min.x, screen->Pos.x);
  c.shownRight = std::min(window->ClipRect.Max.x, screen->Pos.x + screen->Size.x);
  return c;
}

// The room a frame of its own width gives its label (a sized button, a
// section's header), for ui/layout_check.
void measureLabel(Control& c, const char* label, float decoration) {
  c.labelWidth = ImGui::CalcTextSize(label, nullptr, true).x;
  c.labelRoom = c.right - c.left - decoration;
}

// A key for component `index` of the control `base` (the x of Position).
std::uint32_t componentKey(ImGuiID base, int index) {
  return ImHashData(&index, sizeof index, base);
}

// An arrow key's step on a slider of the mirror: a hundredth of the range,
// so that Page Up/Down (ten steps) crosses it in ten presses.
float stepOf(float min, float max) {
  return (max - min) / 100.0f;
}

// A linear slider of the mirror: its value, range, steps and the text the
// slider shows.
Control sliderControl(std::uint32_t key, std::string name, float value, float min, float max, const char* format) {
  Control c = lastItem(Role::Slider, key, std::move(name));
  c.value = value;
  c.min = min;
  c.max = max;
  c.step = stepOf(min, max);
  char text[48];
  std::snprintf(text, sizeof text, format, static_cast<double>(shownValue(value, format)));
  c.valueText = text;
  return c;
}

// What the mirror asked of the linear slider `key` (a value, or steps):
// applied to `value` within the file's limits; true when something came.
bool takeSliderInput(std::uint32_t key, float* value, const ParameterRange& range) {
  bool came = false;
  if (const auto v = accessible::takeValue(key)) {
    *value = keepInFileLimits(*v, range);
    came = true;
  }
  if (const auto steps = accessible::takeSteps(key)) {
    *value = std::clamp(*value + *steps * stepOf(range.min, range.max), range.min, range.max);
    came = true;
  }
  return came;
}

// A vector's components as a screen reader names them ("Position x",
// "Diffuse red"): formats of the row's name. The axes are letters in every
// language; the colours are words, said in the page's language (tr them).
constexpr const char* kAxes[] = {"%s x", "%s y", "%s z"};
// TRANSLATORS: a screen reader's name of a colour field's red component; %s is the row's name ("Diffuse").
constexpr const char* kChannels[] = {i18n::trNoop("%s red"), i18n::trNoop("%s green"), i18n::trNoop("%s blue")};

// `format` (a translation with one %s) filled with `name`.
std::string withName(const char* format, const std::string& name) {
  return formatted(format, name.c_str());
}

// A vector's components as sliders of the mirror, where ImGui drew the row
// (split in three, as SliderFloat3 and ColorEdit3 lay them out).
// `fieldsWidth`: the three fields' width together, from the row's left
// edge (the label and a colour's swatch come after them).
void recordComponents(ImGuiID base, const char* label, const glm::vec3& value, const ParameterRange& range,
                      const char* format, const char* const* componentNames, float fieldsWidth) {
  if (!accessible::recording()) {
    return;
  }
  const std::string name = accessible::visibleName(label);
  const ImVec2 rowMin = ImGui::GetItemRectMin();
  const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
  const float width = (fieldsWidth - 2.0f * spacing) / 3.0f;
  for (int c = 0; c < 3; ++c) {
    Control control =
        sliderControl(componentKey(base, c), withName(componentNames[c], name), value[c], range.min, range.max, format);
    control.group = name;
    control.left = rowMin.x + (width + spacing) * static_cast<float>(c);
    control.right = control.left + width;
    accessible::record(std::move(control));
  }
}

// The width three fields need to show `format` at both ends of `range`,
// side by side as SliderFloat3 and ColorEdit3 lay them out.
float threeFieldsWidth(const char* format, const ParameterRange& range) {
  char low[32];
  char high[32];
  std::snprintf(low, sizeof low, format, static_cast<double>(range.min));
  std::snprintf(high, sizeof high, format, static_cast<double>(range.max));
  const ImGuiStyle& style = ImGui::GetStyle();
  const float text = std::max(ImGui::CalcTextSize(low).x, ImGui::CalcTextSize(high).x);
  return 3.0f * (text + 2.0f * style.FramePadding.x) + 2.0f * style.ItemInnerSpacing.x;
}

// A row of three fields `needed` wide (and `extra` after them: a colour's
// swatch) with its label after them, as ImGui draws it when that fits in
// the item width. Else the label is drawn now, on its own line, and the row
// is drawn without it at the whole width: returns that width, and the label
// to draw the row with (its ## part alone, so ImGui draws no text). The
// mirror's key stays the label's, so a screen reader sees one control.
struct RowLayout {
  std::string label;
  float width;
};
RowLayout rowLayout(const char* label, float needed, float extra) {
  const float width = ImGui::CalcItemWidth();
  const char* end = ImGui::FindRenderedTextEnd(label);
  if (width >= needed + extra || end == label) {
    return {label, width};
  }
  ImGui::TextUnformatted(label, end);
  return {std::string("##") + label, ImGui::GetContentRegionAvail().x};
}

// The mirror's input for the components of `base`: true when one changed.
bool takeComponents(ImGuiID base, glm::vec3* value, const ParameterRange& range) {
  const glm::vec3 before = *value;
  for (int c = 0; c < 3; ++c) {
    takeSliderInput(componentKey(base, c), &(*value)[c], range);
  }
  return *value != before;
}

}  // namespace

bool button(const char* label, float width, float height, const char* name) {
  const ImGuiID key = ImGui::GetID(label);
  const bool pressed = pressedOrAsked(key, ImGui::Button(label, ImVec2(width, height)));
  if (accessible::recording()) {
    Control c = lastItem(Role::Button, key, name ? name : accessible::visibleName(label));
    if (width > 0.0f) {  // else ImGui sized it to its label
      measureLabel(c, label, 2.0f * ImGui::GetStyle().FramePadding.x);
    }
    accessible::record(std::move(c));
  }
  return pressed;
}

bool smallButton(const char* label, const char* name) {
  const ImGuiID key = ImGui::GetID(label);
  const bool pressed = pressedOrAsked(key, ImGui::SmallButton(label));
  if (accessible::recording()) {
    accessible::record(lastItem(Role::Button, key, name ? name : accessible::visibleName(label)));
  }
  return pressed;
}

bool arrowButton(const char* id, int dir, const char* name) {
  const ImGuiID key = ImGui::GetID(id);
  const bool pressed = pressedOrAsked(key, ImGui::ArrowButton(id, dir));
  if (accessible::recording()) {
    accessible::record(lastItem(Role::Button, key, name));
  }
  return pressed;
}

bool checkbox(const char* label, bool* value) {
  const ImGuiID key = ImGui::GetID(label);
  // Toggled before it is drawn, so that it is drawn as it now is.
  const bool toggled = pressedOrAsked(key, false);
  if (toggled) {
    *value = !*value;
  }
  const char* shownEnd = ImGui::FindRenderedTextEnd(label);
  if (choiceWidth(label) <= ImGui::GetContentRegionAvail().x || shownEnd == label) {
    const bool changed = ImGui::Checkbox(label, value) || toggled;
    if (accessible::recording()) {
      Control c = lastItem(Role::Checkbox, key, accessible::visibleName(label));
      c.checked = *value;
      accessible::record(std::move(c));
    }
    return changed;
  }
  // Longer than its row (a long translation at presentation's ×2): the box,
  // and its words wrapped beside it, which a click toggles as ImGui's own
  // label would. (A checkbox's label cannot wrap in Dear ImGui 1.86.)
  ImGui::PushID(label);
  bool changed = ImGui::Checkbox("##box", value) || toggled;
  ImGui::PopID();
  const float boxLeft = ImGui::GetItemRectMin().x;
  ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(label, shownEnd);
  ImGui::PopTextWrapPos();
  if (ImGui::IsItemClicked()) {
    *value = !*value;
    changed = true;
  }
  if (accessible::recording()) {
    Control c = lastItem(Role::Checkbox, key, accessible::visibleName(label));
    c.left = boxLeft;  // the box and its words, as one control
    c.checked = *value;
    accessible::record(std::move(c));
  }
  return changed;
}

bool radio(const char* group, const char* label, bool active) {
  const ImGuiID key = ImGui::GetID(label);
  const bool pressed = pressedOrAsked(key, ImGui::RadioButton(label, active));
  if (accessible::recording()) {
    Control c = lastItem(Role::Radio, key, accessible::visibleName(label));
    c.group = group;
    c.checked = active;
    accessible::record(std::move(c));
  }
  return pressed;
}

namespace {

bool sectionOf(const char* label, bool defaultOpen, int level, bool treeNode) {
  const ImGuiID key = ImGui::GetID(label);
  const ImGuiTreeNodeFlags flags =
      (defaultOpen ? ImGuiTreeNodeFlags_DefaultOpen : 0) | (treeNode ? 0 : ImGuiTreeNodeFlags_CollapsingHeader);
  if (accessible::takeActivate(key)) {
    ImGui::SetNextItemOpen(!ImGui::TreeNodeBehaviorIsOpen(key, flags));
  }
  const bool open = treeNode ? ImGui::TreeNodeEx(label, flags) : ImGui::CollapsingHeader(label, flags);
  if (accessible::recording()) {
    Control c = lastItem(Role::Section, key, accessible::visibleName(label));
    c.checked = open;
    c.level = level;
    // The arrow before the label, and the frame's padding each side of them.
    const ImGuiStyle& style = ImGui::GetStyle();
    measureLabel(c, label, ImGui::GetFontSize() + style.FramePadding.x * (treeNode ? 1.0f : 3.0f));
    accessible::record(std::move(c));
  }
  return open;
}

}  // namespace

bool section(const char* label, bool defaultOpen) {
  return sectionOf(label, defaultOpen, 2, false);
}

bool treeSection(const char* label, bool defaultOpen) {
  return sectionOf(label, defaultOpen, 3, true);
}

namespace {

// The menus open now, innermost last: the group of the items drawn in them.
std::vector<std::string>& openMenus() {
  static std::vector<std::string> menus;
  return menus;
}

// Where a menu's label (or a combo's box) `key` is drawn, just after its
// BeginMenu / BeginCombo: ImGui's last item while it is closed, kept for
// when it is open, since an open one leaves ImGui's last item in its popup.
ImRect openerRect(ImGuiID key, bool open) {
  static std::vector<std::pair<ImGuiID, ImRect>> closedRects;
  auto known = std::find_if(closedRects.begin(), closedRects.end(), [key](const auto& r) { return r.first == key; });
  const ImRect last(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  if (open) {
    return known != closedRects.end() ? known->second : last;
  }
  if (known == closedRects.end()) {
    closedRects.emplace_back(key, last);
  } else {
    known->second = last;
  }
  return last;
}

// A text the mirror typed into the field `key`, put into `text` (not while
// the field is disabled); true when it changed it.
bool takeTypedText(ImGuiID key, std::string* text) {
  std::optional<std::string> typed = accessible::takeText(key);
  if (!typed || itemsDisabled() || *typed == *text) {
    return false;
  }
  *text = std::move(*typed);
  return true;
}

}  // namespace

bool beginMenu(const char* label, bool enabled) {
  const ImGuiID key = ImGui::GetID(label);
  const bool wasOpen = ImGui::IsPopupOpen(key, ImGuiPopupFlags_None);
  const bool asked = accessible::takeActivate(key) && enabled;
  if (asked && !wasOpen) {
    ImGui::OpenPopup(key);
  }
  const bool open = ImGui::BeginMenu(label, enabled);
  if (open && asked && wasOpen) {
    // The mirror's second press closes it, as a second click does: this menu
    // alone (CloseCurrentPopup would close a submenu's parents too, and the
    // page's ← out of View ▸ Theme must leave View open).
    ImGui::ClosePopupToLevel(ImGui::GetCurrentContext()->BeginPopupStack.Size - 1, true);
  }
  if (accessible::recording()) {
    Control c = lastItem(Role::Menu, key, accessible::visibleName(label));
    const ImRect rect = openerRect(key, open);
    c.left = rect.Min.x;
    c.top = rect.Min.y;
    c.right = rect.Max.x;
    c.bottom = rect.Max.y;
    c.group = openMenus().empty() ? std::string() : openMenus().back();  // a submenu's menu
    c.checked = open;
    c.disabled = !enabled;
    accessible::record(std::move(c));
  }
  if (open) {
    openMenus().push_back(accessible::visibleName(label));
  }
  return open;
}

void endMenu() {
  if (!openMenus().empty()) {
    openMenus().pop_back();
  }
  ImGui::EndMenu();
}

bool beginPopupMenu(const char* id, const char* name) {
  if (!ImGui::BeginPopup(id)) {
    return false;
  }
  openMenus().emplace_back(name);
  return true;
}

void endPopupMenu() {
  if (!openMenus().empty()) {
    openMenus().pop_back();
  }
  ImGui::EndPopup();
}

bool menuItem(const char* label, const char* shortcut, std::optional<bool> checked, bool enabled) {
  const ImGuiID key = ImGui::GetID(label);
  bool chosen = ImGui::MenuItem(label, shortcut, checked.value_or(false), enabled);
  if (!chosen && accessible::takeActivate(key) && enabled && !itemsDisabled()) {
    chosen = true;
    ImGui::CloseCurrentPopup();  // and the menus it is in, as a click does
  }
  if (accessible::recording()) {
    Control c = lastItem(Role::MenuItem, key, accessible::visibleName(label));
    c.group = openMenus().empty() ? std::string() : openMenus().back();
    c.description = shortcut ? shortcut : "";
    c.checkable = checked.has_value();
    c.checked = checked.value_or(false);
    c.disabled = c.disabled || !enabled;
    accessible::record(std::move(c));
  }
  return chosen;
}

namespace {

void recordTextField(ImGuiID key, const char* label, const char* name, const std::string& text, bool multiline,
                     bool readOnly = false) {
  if (accessible::recording()) {
    Control c = lastItem(Role::TextField, key, name ? name : accessible::visibleName(label));
    c.valueText = text;
    c.multiline = multiline;
    c.readOnly = readOnly;
    accessible::record(std::move(c));
  }
}

}  // namespace

bool inputText(const char* label, const char* hint, std::string* text, const char* name) {
  const ImGuiID key = ImGui::GetID(label);
  const bool fromMirror = takeTypedText(key, text);
  const bool changed = ImGui::InputTextWithHint(label, hint ? hint : "", text) || fromMirror;
  recordTextField(key, label, name, *text, false);
  return changed;
}

bool inputTextMultiline(const char* label, std::string* text, float width, float height, const char* name, int flags,
                        int (*callback)(ImGuiInputTextCallbackData*), void* user) {
  const ImGuiID key = ImGui::GetID(label);
  // A read-only field's text is the program's: nothing typed on the page replaces it.
  const bool readOnly = (flags & ImGuiInputTextFlags_ReadOnly) != 0;
  const bool fromMirror = !readOnly && takeTypedText(key, text);
  const bool changed =
      ImGui::InputTextMultiline(label, text, ImVec2(width, height), flags, callback, user) || fromMirror;
  recordTextField(key, label, name, *text, true, readOnly);
  return changed;
}

void codeText(const char* id, const std::string& text, float width, float height, const char* name) {
  const ImGuiID key = ImGui::GetID(id);
  // A field's look, the text soft-wrapped at its edge as an editor's: long
  // lines of code stay whole without a scroll bar across.
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImGui::GetStyleColorVec4(ImGuiCol_FrameBg));
  ImGui::PushStyleVar(ImGuiStyleVar_ChildRounding, ImGui::GetStyle().FrameRounding);
  ImGui::BeginChild(id, ImVec2(width, height), true);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(text.data(), text.data() + text.size());
  ImGui::PopTextWrapPos();
  ImGui::EndChild();
  ImGui::PopStyleVar();
  ImGui::PopStyleColor();
  recordTextField(key, id, name, text, true, true);  // the child's rectangle: EndChild's item
}

namespace {

// A line of text's key: its place among the lines of its ID scope (window,
// tree node, PushID) in this frame, not its words, so that a line whose
// numbers change (the probe's read-out, a score, a live status) stays the
// same element on the page: a screen reader keeps its place on it, and a
// live region's change is announced as a change, not as a new element.
ImGuiID textPlaceKey(const char* kind) {
  static const ImGuiContext* context = nullptr;
  static int frame = -1;
  static std::unordered_map<ImGuiID, int> lines;
  if (ImGui::GetCurrentContext() != context || ImGui::GetFrameCount() != frame) {
    context = ImGui::GetCurrentContext();
    frame = ImGui::GetFrameCount();
    lines.clear();
  }
  const int place = lines[ImGui::GetID(kind)]++;
  ImGui::PushID(place);
  const ImGuiID key = ImGui::GetID(kind);
  ImGui::PopID();
  return key;
}

}  // namespace

namespace {

// Chinese (and Japanese) characters, their punctuation and full-width forms:
// a line may break between any two of them.
bool breaksAnywhere(unsigned int c) {
  return (c >= 0x2E80 && c <= 0x9FFF) || (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFF00 && c <= 0xFFEF);
}

// Punctuation that must not start a line (，。）) or end one (（「).
bool closesLine(unsigned int c) {
  return c == 0x3001 || c == 0x3002 || c == 0xFF0C || c == 0xFF1A || c == 0xFF1B || c == 0xFF01 || c == 0xFF1F ||
         c == 0xFF09 || c == 0x300D || c == 0x300F || c == 0x3011;
}
bool opensLine(unsigned int c) {
  return c == 0xFF08 || c == 0x300C || c == 0x300E || c == 0x3010;
}

}  // namespace

// `words` with a line break wherever the next piece would pass `width`, set
// as Chinese is: a line may break between any two CJK characters, and not
// before a closing mark nor after an opening one. Dear ImGui 1.86 breaks
// only at spaces and after ASCII punctuation, cutting a "word" anywhere only
// when it is longer than a whole line, so a Chinese clause went down to the
// next line whole and left the one above half empty. Pieces are a word of
// other scripts, a run of spaces, or one CJK character (with the
// punctuation that goes with it).
std::string linesBrokenAt(std::string_view words, float width) {
  const ImFont* font = ImGui::GetFont();
  const float size = ImGui::GetFontSize();
  const auto widthOf = [&](std::string_view piece) {
    return font->CalcTextSizeA(size, FLT_MAX, 0.0f, piece.data(), piece.data() + piece.size()).x;
  };
  const auto decode = [&](std::size_t at, unsigned int* c) {
    return static_cast<std::size_t>(std::max(1, ImTextCharFromUtf8(c, words.data() + at, words.data() + words.size())));
  };
  std::string out;
  float line = 0.0f;
  std::size_t i = 0;
  while (i < words.size()) {
    unsigned int c = 0;
    std::size_t end = i + decode(i, &c);
    if (c == '\n') {
      out += '\n';
      line = 0.0f;
      i = end;
      continue;
    }
    const bool space = c == ' ';
    if (breaksAnywhere(c)) {
      // One character, with the closing punctuation after it; an opening
      // one goes with the character it opens.
      bool opening = opensLine(c);
      while (end < words.size()) {
        unsigned int next = 0;
        const std::size_t length = decode(end, &next);
        if (!(closesLine(next) || opening)) {
          break;
        }
        opening = opensLine(next);
        end += length;
      }
    } else {
      while (end < words.size()) {
        unsigned int next = 0;
        const std::size_t length = decode(end, &next);
        if (next == '\n' || breaksAnywhere(next) || (next == ' ') != space) {
          break;
        }
        end += length;
      }
    }
    const std::string_view piece = words.substr(i, end - i);
    const float w = widthOf(piece);
    if (line > 0.0f && line + w > width) {
      out += '\n';
      line = 0.0f;
      if (space) {
        i = end;  // a break takes the place of the spaces
        continue;
      }
    }
    out += piece;
    line += w;
    i = end;
  }
  return out;
}

namespace {

bool hasCharactersThatBreakAnywhere(std::string_view words) {
  for (std::size_t i = 0; i < words.size();) {
    unsigned int c = 0;
    i += static_cast<std::size_t>(std::max(1, ImTextCharFromUtf8(&c, words.data() + i, words.data() + words.size())));
    if (breaksAnywhere(c)) {
      return true;
    }
  }
  return false;
}

}  // namespace

void text(std::string_view words, bool wrapped) {
  if (wrapped) {
    ImGui::PushTextWrapPos(0.0f);
  }
  const float wrapPos = ImGui::GetCurrentWindowRead()->DC.TextWrapPos;
  if (wrapPos >= 0.0f && hasCharactersThatBreakAnywhere(words)) {
    const std::string lines = linesBrokenAt(words, ImGui::CalcWrapWidthForPos(ImGui::GetCursorScreenPos(), wrapPos));
    ImGui::PushTextWrapPos(-1.0f);  // broken here: ImGui's own wrapping would measure them again, wider
    ImGui::TextUnformatted(lines.data(), lines.data() + lines.size());
    ImGui::PopTextWrapPos();
  } else {
    ImGui::TextUnformatted(words.data(), words.data() + words.size());
  }
  if (wrapped) {
    ImGui::PopTextWrapPos();
  }
  if (accessible::recording() && !words.empty()) {
    accessible::record(lastItem(Role::Text, textPlaceKey("##text"), std::string(words)));
  }
}

void announcement(std::string_view words, bool urgent) {
  ImGui::TextUnformatted(words.data(), words.data() + words.size());
  if (accessible::recording() && !words.empty()) {
    // An alert and a status are told apart by their keys: the page makes an element's role once.
    Control c = lastItem(Role::Text, textPlaceKey(urgent ? "##alert" : "##status"), std::string(words));
    c.group = urgent ? "alert" : "status";
    accessible::record(std::move(c));
  }
}

void describeAsText(std::string_view words) {
  if (accessible::recording() && !words.empty()) {
    accessible::record(lastItem(Role::Text, ImGui::GetItemID() ^ 0x7e47u, std::string(words)));
  }
}

void textColored(const ImVec4& colour, std::string_view words) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  text(words);
  ImGui::PopStyleColor();
}

void textDisabled(std::string_view words) {
  textColored(ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], words);
}

bool selectable(const char* label, bool selected, const char* name) {
  const ImGuiID key = ImGui::GetID(label);
  const bool pressed = pressedOrAsked(key, ImGui::Selectable(label, selected));
  if (accessible::recording()) {
    Control c = lastItem(Role::Button, key, name ? name : accessible::visibleName(label));
    accessible::record(std::move(c));
  }
  return pressed;
}

void keepWindowOnScreen() {
  const ImGuiViewport* screen = ImGui::GetMainViewport();
  const ImVec2 pos = ImGui::GetWindowPos();
  const ImVec2 size = ImGui::GetWindowSize();
  const ImVec2 min = screen->WorkPos;
  const ImVec2 max(screen->WorkPos.x + screen->WorkSize.x, screen->WorkPos.y + screen->WorkSize.y);
  const ImVec2 kept(std::max(min.x, std::min(pos.x, max.x - size.x)), std::max(min.y, std::min(pos.y, max.y - size.y)));
  if (kept.x != pos.x || kept.y != pos.y) {
    ImGui::SetWindowPos(kept);
  }
}

void windowHeading(const char* title, bool* open) {
  if (!accessible::recording() && open == nullptr) {
    return;
  }
  ImGuiWindow* window = ImGui::GetCurrentWindow();
  const ImGuiID closeKey = ImGui::GetID("##mirror-close");
  if (open != nullptr && accessible::takeActivate(closeKey)) {
    *open = false;
  }
  if (!accessible::recording()) {
    return;
  }
  const ImRect bar = window->TitleBarRect();
  const ImRect whole = window->Rect();
  const bool titled = !(window->Flags & ImGuiWindowFlags_NoTitleBar);
  Control heading;
  heading.key = ImGui::GetID("##mirror-heading");
  heading.role = Role::Heading;
  heading.name = title;
  heading.level = 2;
  const ImRect place = titled ? bar : ImRect(whole.Min, ImVec2(whole.Max.x, whole.Min.y + ImGui::GetFrameHeight()));
  heading.left = place.Min.x;
  heading.top = place.Min.y;
  heading.right = place.Max.x;
  heading.bottom = place.Max.y;
  accessible::record(heading);
  if (open != nullptr) {
    // Over the title bar's ×, which Dear ImGui draws at its right end.
    const float size = ImGui::GetFontSize();
    Control close = heading;
    close.key = closeKey;
    close.role = Role::Button;
    close.closesWindow = true;
    // TRANSLATORS: a screen reader's name of a window's close button (its ×); %s is the window's title.
    close.name = withName(i18n::tr("Close %s"), title);
    close.left = place.Max.x - size - ImGui::GetStyle().FramePadding.x * 2.0f;
    accessible::record(std::move(close));
  }
}

bool ctrlClickedNext(const char* id, float width) {
  if (!ImGui::GetIO().KeyCtrl) {
    return false;
  }
  const ImVec2 at = ImGui::GetCursorScreenPos();
  ImGui::PushID(id);
  const bool clicked = ImGui::InvisibleButton("##reset", ImVec2(std::max(1.0f, width), ImGui::GetFrameHeight()));
  ImGui::PopID();
  // The slider goes where the button went; it is not hovered under Ctrl
  // (the button is, being first), so it never sees the click.
  ImGui::SetCursorScreenPos(at);
  return clicked;
}

float labelColumn() {
  return ImGui::GetFontSize() * 7.0f;
}

bool logSlider(const char* label, float* value, const ParameterRange& range, std::span<const SliderBand> bands) {
  ImGui::PushID(label);
  const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
  const float fieldWidth = ImGui::GetFontSize() * 5.0f;
  // Row 1: the name, and a field for an exact value at the right.
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(label, ImGui::FindRenderedTextEnd(label));  // not its "##id"
  ImGui::SameLine(ImGui::GetContentRegionMax().x - fieldWidth);
  ImGui::SetNextItemWidth(fieldWidth);
  bool changed = false;
  float typed = *value;
  const ImGuiID exactKey = ImGui::GetID("##exact");
  const ImGuiID logKey = ImGui::GetID("##log");
  for (const ImGuiID key : {exactKey, logKey}) {
    if (const auto v = accessible::takeValue(key)) {
      *value = glm::clamp(*v, range.min, range.max);
      typed = *value;
      changed = true;
    }
  }
  if (const auto steps = accessible::takeSteps(logKey)) {
    // Steps in the slider's log space: a hundredth of its length each.
    const float u = glm::clamp(valueToLogSlider(range, *value) + *steps / 100.0f, 0.0f, 1.0f);
    *value = logSliderToValue(range, u);
    typed = *value;
    changed = true;
  }
  if (ImGui::InputFloat("##exact", &typed, 0.0f, 0.0f, "%.1f", ImGuiInputTextFlags_EnterReturnsTrue)) {
    *value = glm::clamp(typed, range.min, range.max);
    changed = true;
  }
  if (accessible::recording()) {
    Control exact = lastItem(Role::Number, exactKey,
                             // TRANSLATORS: a screen reader's name of the number field beside a slider named %s.
                             withName(i18n::tr("%s, exact value"), accessible::visibleName(label)));
    exact.value = *value;
    exact.min = range.min;
    exact.max = range.max;
    exact.step = 0.1f;
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(*value));
    exact.valueText = text;
    accessible::record(std::move(exact));
  }
  tooltip(i18n::tr("Type an exact value and press Enter"));

  // Row 2: the slider over the whole width, moving in log space.
  float u = valueToLogSlider(range, *value);
  char shown[64];
  std::snprintf(shown, sizeof shown, *value < 10.0f ? "%.2f" : (*value < 1000.0f ? "%.1f" : "%.0f"),
                static_cast<double>(*value));
  if (ctrlClickedNext("##log", ImGui::GetContentRegionAvail().x)) {
    *value = range.defaultValue;
    changed = true;
  }
  ImGui::SetNextItemWidth(-1.0f);
  if (legibleSliderFloat("##log", &u, 0.0f, 1.0f, shown, ImGuiSliderFlags_NoInput)) {
    *value = logSliderToValue(range, u);
    changed = true;
  }
  if (accessible::recording()) {
    Control slider = lastItem(Role::Slider, logKey, accessible::visibleName(label));
    slider.value = *value;
    slider.min = range.min;
    slider.max = range.max;
    slider.step = 0.0f;  // steps in log space: 100 from end to end, each about ×1.1 of α
    slider.valueText = shown;
    accessible::record(std::move(slider));
  }
  const ImVec2 min = ImGui::GetItemRectMin();
  const ImVec2 max = ImGui::GetItemRectMax();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  // Bands along the frame's lower edge, so the value text stays legible.
  const float bandHeight = std::max(3.0f, (max.y - min.y) * 0.2f);
  for (const SliderBand& b : bands) {
    const float x0 = sliderX(min, max, valueToLogSlider(range, b.from));
    const float x1 = sliderX(min, max, valueToLogSlider(range, b.to));
    draw->AddRectFilled(ImVec2(x0, max.y - bandHeight), ImVec2(x1, max.y), b.colour);
  }

  // Row 3: decade ticks.
  const float lineHeight = ImGui::GetTextLineHeight();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImU32 tickColour = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  ImGui::Dummy(ImVec2(max.x - min.x, lineHeight * 1.1f));
  for (float decade = std::max(1.0f, range.min); decade <= range.max * 1.0001f; decade *= 10.0f) {
    const float x = sliderX(min, max, valueToLogSlider(range, decade));
    draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + lineHeight * 0.3f), tickColour);
    char text[16];
    if (decade >= 1000.0f) {
      std::snprintf(text, sizeof text, "%gk", static_cast<double>(decade / 1000.0f));
    } else {
      std::snprintf(text, sizeof text, "%g", static_cast<double>(decade));
    }
    const float w = ImGui::CalcTextSize(text).x;
    const float tx = std::clamp(x - w * 0.5f, min.x, max.x - w);
    draw->AddText(ImVec2(tx, origin.y + lineHeight * 0.2f), tickColour, text);
  }
  // Row 4: what the bands mean.
  for (const SliderBand& b : bands) {
    const float box = lineHeight * 0.7f;
    if (&b != bands.data()) {
      // On this row if it fits, else the next (200 % text in a narrow sidebar).
      const float next = ImGui::GetFontSize() + box + spacing + ImGui::CalcTextSize(b.label).x;
      if (ImGui::GetItemRectMax().x + next <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x) {
        ImGui::SameLine(0.0f, ImGui::GetFontSize());
      }
    }
    const ImVec2 p = ImGui::GetCursorScreenPos();
    draw->AddRectFilled(ImVec2(p.x, p.y + (lineHeight - box) * 0.5f),
                        ImVec2(p.x + box, p.y + (lineHeight + box) * 0.5f), b.colour, 2.0f);
    ImGui::Dummy(ImVec2(box + spacing, lineHeight));
    ImGui::SameLine(0.0f, 0.0f);
    ImGui::TextDisabled("%s", b.label);
  }
  ImGui::PopID();
  return changed;
}

namespace {

void recordSlider(ImGuiID key, const char* label, float value, const ParameterRange& range, const char* format) {
  if (accessible::recording()) {
    accessible::record(sliderControl(key, accessible::visibleName(label), value, range.min, range.max, format));
  }
}

}  // namespace

bool slider(const char* label, float* value, const ParameterRange& range, const char* format,
            std::optional<float> resetTo) {
  const ImGuiID key = ImGui::GetID(label);
  if (ctrlClickedNext(label, ImGui::CalcItemWidth())) {
    const float reset = resetTo.value_or(range.defaultValue);
    const bool changed = *value != reset;
    *value = reset;
    legibleSliderFloat(label, value, range.min, range.max, format);  // drawn, not hovered
    recordSlider(key, label, *value, range, format);
    return changed;
  }
  const float before = *value;
  const bool fromMirror = takeSliderInput(key, value, range) && *value != before;
  float shown = shownValue(*value, format);
  const bool changed = legibleSliderFloat(label, &shown, range.min, range.max, format,
                                          range.logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
  if (changed) {
    *value = keepInFileLimits(shown, range);
  }
  recordSlider(key, label, *value, range, format);
  return changed || fromMirror;
}

namespace {

// A slider's label drawn after it, as ImGui does, where it fits in the
// window beside the item width; else (a long translation, 200 % text) on a
// line of its own above the slider, which then takes the whole width (or
// the width the caller set). Returns the label to draw the slider with.
std::string labelBesideOrAbove(const char* label) {
  const char* end = ImGui::FindRenderedTextEnd(label);
  if (end == label) {
    return label;
  }
  const bool widthSet = (GImGui->NextItemData.Flags & ImGuiNextItemDataFlags_HasWidth) != 0;
  const float width = ImGui::CalcItemWidth();
  const float needed = width + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, end).x;
  if (needed <= ImGui::GetContentRegionAvail().x) {
    return label;
  }
  ImGui::TextUnformatted(label, end);
  ImGui::SetNextItemWidth(widthSet ? width : -FLT_MIN);
  return std::string("##") + label;
}

}  // namespace

bool clampedSlider(const char* label, const char* name, glm::vec3* value, int components, float min, float max,
                   const char* format, bool logarithmic) {
  const ImGuiID key = ImGui::GetID(label);
  const ParameterRange range{"", min, max, min, logarithmic};
  const glm::vec3 before = *value;
  if (components == 3) {
    takeComponents(key, value, range);
  } else {
    takeSliderInput(key, &value->x, range);
  }
  const bool fromMirror = *value != before;
  const ImGuiSliderFlags flags =
      ImGuiSliderFlags_AlwaysClamp | (logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
  const std::string shown = labelBesideOrAbove(label);
  const bool moved = components == 3 ? legibleSliderFloat3(shown.c_str(), &value->x, min, max, format, flags)
                                     : legibleSliderFloat(shown.c_str(), &value->x, min, max, format, flags);
  if (accessible::recording()) {
    if (components == 3) {
      recordComponents(key, name, *value, range, format, kAxes, ImGui::GetItemRectSize().x);
    } else {
      accessible::record(sliderControl(key, name, value->x, min, max, format));
    }
  }
  return moved || fromMirror;
}

bool rangeSlider(const char* label, float* value, float min, float max, const char* format, bool logarithmic,
                 const char* name) {
  glm::vec3 v(*value, 0.0f, 0.0f);
  const std::string spoken = name ? std::string(name) : accessible::visibleName(label);
  const bool changed = clampedSlider(label, spoken.c_str(), &v, 1, min, max, format, logarithmic);
  *value = v.x;
  return changed;
}

bool intSlider(const char* label, int* value, int min, int max, const char* name) {
  const ImGuiID key = ImGui::GetID(label);
  const int before = *value;
  const ParameterRange range{"", static_cast<float>(min), static_cast<float>(max), static_cast<float>(min), false};
  auto asked = static_cast<float>(*value);
  if (const auto v = accessible::takeValue(key)) {
    asked = *v;
  }
  if (const auto steps = accessible::takeSteps(key)) {
    // A whole step at least: a hundredth of 1 – 8 lights is no step at all.
    asked += *steps * std::max(1.0f, stepOf(range.min, range.max));
  }
  *value = std::clamp(static_cast<int>(std::lround(asked)), min, max);
  const bool fromMirror = *value != before;
  const std::string shown = labelBesideOrAbove(label);
  const bool moved = legibleSliderInt(shown.c_str(), value, min, max, "%d", ImGuiSliderFlags_AlwaysClamp);
  if (accessible::recording()) {
    Control c = sliderControl(key, name ? name : accessible::visibleName(label), static_cast<float>(*value), range.min,
                              range.max, "%.0f");
    c.step = std::max(1.0f, c.step);
    accessible::record(std::move(c));
  }
  return moved || fromMirror;
}

bool intFields2(const char* label, int value[2], const char* first, const char* second) {
  const ImGuiID key = ImGui::GetID(label);
  bool fromMirror = false;
  for (int i = 0; i < 2; ++i) {
    if (const auto v = accessible::takeValue(componentKey(key, i)); v && std::isfinite(*v)) {
      const int asked = static_cast<int>(std::lround(std::clamp(*v, -1e9f, 1e9f)));
      fromMirror |= asked != value[i];
      value[i] = asked;
    }
  }
  const bool typed = ImGui::InputInt2(label, value);
  if (accessible::recording()) {
    const ImVec2 min = ImGui::GetItemRectMin();
    const float width = (ImGui::CalcItemWidth() - ImGui::GetStyle().ItemInnerSpacing.x) * 0.5f;
    for (int i = 0; i < 2; ++i) {
      Control c = lastItem(Role::Number, componentKey(key, i), i == 0 ? first : second);
      c.value = static_cast<float>(value[i]);
      c.min = 1.0f;
      c.max = 1e9f;
      c.step = 1.0f;
      c.left = min.x + (width + ImGui::GetStyle().ItemInnerSpacing.x) * static_cast<float>(i);
      c.right = c.left + width;
      accessible::record(std::move(c));
    }
  }
  return typed || fromMirror;
}

bool combo(const char* label, int* index, std::span<const std::string> options, const char* preview, const char* name) {
  const ImGuiID key = ImGui::GetID(label);
  const int count = static_cast<int>(options.size());
  bool changed = false;
  if (const auto v = accessible::takeValue(key); v && count > 0 && !itemsDisabled()) {
    const int asked = std::clamp(static_cast<int>(std::lround(*v)), 0, count - 1);
    changed = asked != *index;
    *index = asked;
  }
  const int shown = count > 0 ? std::clamp(*index, 0, count - 1) : 0;
  const char* closed = preview ? preview : (count > 0 ? options[static_cast<std::size_t>(shown)].c_str() : "");
  const bool open = ImGui::BeginCombo(label, closed);
  const ImRect frame = openerRect(key, open);
  if (open) {
    for (int i = 0; i < count; ++i) {
      if (ImGui::Selectable(options[static_cast<std::size_t>(i)].c_str(), i == shown)) {
        changed |= i != *index;
        *index = i;
      }
    }
    ImGui::EndCombo();
  }
  if (accessible::recording()) {
    Control c = lastItem(Role::Combo, key, name ? name : accessible::visibleName(label));
    c.left = frame.Min.x;
    c.top = frame.Min.y;
    c.right = frame.Max.x;
    c.bottom = frame.Max.y;
    c.value = static_cast<float>(shown);
    for (int i = 0; i < count; ++i) {
      c.valueText += (i ? "\n" : "") + options[static_cast<std::size_t>(i)];
    }
    accessible::record(std::move(c));
  }
  return changed;
}

bool slider3(const char* label, glm::vec3* value, const ParameterRange& range, const char* format,
             std::optional<glm::vec3> resetTo) {
  const ImGuiID key = ImGui::GetID(label);
  const RowLayout row = rowLayout(label, threeFieldsWidth(format, range), 0.0f);
  const float fields = row.width;
  if (ctrlClickedNext(label, fields)) {
    const glm::vec3 reset = resetTo.value_or(glm::vec3(range.defaultValue));
    const bool changed = *value != reset;
    *value = reset;
    ImGui::SetNextItemWidth(fields);
    legibleSliderFloat3(row.label.c_str(), &value->x, range.min, range.max, format);
    recordComponents(key, label, *value, range, format, kAxes, fields);
    return changed;
  }
  const bool fromMirror = takeComponents(key, value, range);
  glm::vec3 shown(shownValue(value->x, format), shownValue(value->y, format), shownValue(value->z, format));
  ImGui::SetNextItemWidth(fields);
  const bool changed = legibleSliderFloat3(row.label.c_str(), &shown.x, range.min, range.max, format);
  if (changed) {
    // Only the components the slider moved: the others keep their exact value.
    for (int c = 0; c < 3; ++c) {
      if (shown[c] != shownValue((*value)[c], format)) {
        (*value)[c] = keepInFileLimits(shown[c], range);
      }
    }
  }
  recordComponents(key, label, *value, range, format, kAxes, fields);
  return changed || fromMirror;
}

namespace {

bool colourEdit(const char* label, glm::vec3* value, const ParameterRange& range, ImGuiColorEditFlags flags) {
  const ImGuiID key = ImGui::GetID(label);
  const bool fromMirror = takeComponents(key, value, range);
  // ColorEdit3's fields share its width with the swatch after them.
  const float swatch = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x;
  const RowLayout row = rowLayout(label, threeFieldsWidth("%.3f", range), swatch);  // ColorEdit3's "%0.3f"
  const float fields = row.width - swatch;
  ImGui::SetNextItemWidth(row.width);
  const bool changed = ImGui::ColorEdit3(row.label.c_str(), &value->x, ImGuiColorEditFlags_Float | flags);
  if (changed) {
    *value = glm::clamp(*value, range.min, range.max);
  }
  const char* channels[] = {i18n::tr(kChannels[0]), i18n::tr(kChannels[1]), i18n::tr(kChannels[2])};
  recordComponents(key, label, *value, range, "%.2f", channels, fields);
  return changed || fromMirror;
}

}  // namespace

bool colour3(const char* label, glm::vec3* value, const ParameterRange& range) {
  return colourEdit(label, value, range, ImGuiColorEditFlags_None);
}

bool intensity3(const char* label, glm::vec3* value, const ParameterRange& range) {
  return colourEdit(label, value, range, ImGuiColorEditFlags_HDR);
}

void sameLineIfFits(const char* nextLabel, float rowWidth) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float next =
      ImGui::GetFrameHeight() + style.ItemInnerSpacing.x + ImGui::CalcTextSize(nextLabel, nullptr, true).x;
  const float end = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + style.ItemSpacing.x + next;
  if (end <= ImGui::GetCursorStartPos().x + rowWidth) {
    ImGui::SameLine();
  }
}

void sameLineOrWrap(float nextWidth, float wrapX) {
  const float end = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + nextWidth;
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (end <= right) {
    ImGui::SameLine();
  } else if (wrapX > 0.0f) {
    ImGui::SetCursorPosX(wrapX);
  }
}

float besideLabel(const char* firstChoice) {
  const float right = ImGui::GetWindowContentRegionMax().x;
  if (labelColumn() + choiceWidth(firstChoice) <= right) {
    ImGui::SameLine(labelColumn());
    return labelColumn();
  }
  return 0.0f;
}

float choiceWidth(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

float buttonWidth(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

void helpMarker(const char* text) {
  accessible::describeLast(text, ImGui::GetItemID());  // the "(?)" explains the control before it
  sameLineOrWrap(ImGui::CalcTextSize("(?)").x);
  ImGui::TextDisabled("(?)");
  tooltip(text);
}

void tooltip(const char* text) {
  tooltip(std::string_view(text));
}

void tooltip(std::string_view text) {
  accessible::describeLast(text, ImGui::GetItemID());
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text.data(), text.data() + text.size());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

}  // namespace lightlab::widgets
