#include "ui/accessible_controls.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace lightlab::accessible {

namespace {

// One viewer, one ImGui context, one frame at a time (the UI thread): the
// list is module state, as ImGui's own context is.
struct Pending {
  Input input;
  int framesWaited = 0;
};

struct State {
  bool recording = false;
  std::vector<Control> building;
  std::vector<Control> finished;
  std::vector<Pending> pending;
};

State& state() {
  static State s;
  return s;
}

const char* roleName(Role role) {
  switch (role) {
    case Role::Section: return "section";
    case Role::Button: return "button";
    case Role::Checkbox: return "checkbox";
    case Role::Radio: return "radio";
    case Role::Slider: return "slider";
    case Role::Number: return "number";
    case Role::Heading: return "heading";
    case Role::Text: return "text";
    case Role::Menu: return "menu";
    case Role::MenuItem: return "menuitem";
    case Role::TextField: return "textfield";
    case Role::Combo: return "combo";
  }
  return "button";
}

// A number for the page; JSON has no infinity or NaN.
double finite(float value) {
  return std::isfinite(value) ? static_cast<double>(value) : 0.0;
}

bool sameControl(const Control& a, const Control& b) {
  return a.key == b.key && a.role == b.role && a.name == b.name && a.group == b.group &&
         a.description == b.description && a.checked == b.checked && a.checkable == b.checkable &&
         a.multiline == b.multiline && a.readOnly == b.readOnly && a.closesWindow == b.closesWindow &&
         a.disabled == b.disabled && a.level == b.level && a.value == b.value && a.min == b.min && a.max == b.max &&
         a.step == b.step && a.valueText == b.valueText && a.left == b.left && a.top == b.top && a.right == b.right &&
         a.bottom == b.bottom;
}

}  // namespace

void setRecording(bool on) {
  state().recording = on;
}

bool recording() {
  return state().recording;
}

void beginFrame() {
  State& s = state();
  s.building.clear();
  // Input for a control no longer drawn (its section closed, its exercise
  // gone) would otherwise apply to whatever later takes its place.
  std::erase_if(s.pending, [](Pending& p) { return ++p.framesWaited > 2; });
}

void record(Control control) {
  if (state().recording) {
    state().building.push_back(std::move(control));
  }
}

void describeLast(std::string_view text, std::uint32_t item) {
  State& s = state();
  if (!s.recording) {
    return;
  }
  if (s.building.empty() || s.building.back().item != item) {
    return;
  }
  // A row's components (Position x, y, z) share the row's item and its
  // group; any other control is one item.
  const std::string group = s.building.back().group;
  for (auto it = s.building.rbegin(); it != s.building.rend() && it->item == item; ++it) {
    if (it != s.building.rbegin() && (group.empty() || it->group != group)) {
      break;
    }
    it->description.assign(text);
  }
}

const std::vector<Control>& controls() {
  return state().finished;
}

bool endFrame() {
  State& s = state();
  if (!s.recording) {
    return false;
  }
  const bool changed =
      !std::equal(s.building.begin(), s.building.end(), s.finished.begin(), s.finished.end(), sameControl);
  std::swap(s.building, s.finished);
  return changed;
}

void post(Input input) {
  state().pending.push_back({std::move(input), 0});
}

bool takeActivate(std::uint32_t key) {
  State& s = state();
  const auto it = std::find_if(s.pending.begin(), s.pending.end(), [key](const Pending& p) {
    return p.input.key == key && p.input.kind == Input::Kind::Activate;
  });
  if (it == s.pending.end()) {
    return false;
  }
  s.pending.erase(it);
  return true;
}

std::optional<float> takeValue(std::uint32_t key) {
  State& s = state();
  const auto it = std::find_if(s.pending.begin(), s.pending.end(), [key](const Pending& p) {
    return p.input.key == key && p.input.kind == Input::Kind::SetValue;
  });
  if (it == s.pending.end()) {
    return std::nullopt;
  }
  const float value = it->input.value;
  s.pending.erase(it);
  return value;
}

std::optional<float> takeSteps(std::uint32_t key) {
  State& s = state();
  std::optional<float> total;
  std::erase_if(s.pending, [key, &total](const Pending& p) {
    if (p.input.key != key || p.input.kind != Input::Kind::Step) {
      return false;
    }
    total = total.value_or(0.0f) + p.input.value;
    return true;
  });
  return total;
}

std::optional<std::string> takeText(std::uint32_t key) {
  State& s = state();
  std::optional<std::string> text;
  std::erase_if(s.pending, [key, &text](Pending& p) {
    if (p.input.key != key || p.input.kind != Input::Kind::SetText) {
      return false;
    }
    text = std::move(p.input.text);  // in the order typed: the last is what the field holds
    return true;
  });
  return text;
}

bool inputWaiting() {
  return !state().pending.empty();
}

std::string controlsJson(const std::vector<Control>& controls) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const Control& c : controls) {
    nlohmann::ordered_json item{{"k", c.key}, {"r", roleName(c.role)}, {"n", c.name}};
    if (!c.group.empty()) {
      item["g"] = c.group;
    }
    if (!c.description.empty()) {
      item["d"] = c.description;
    }
    if (c.checked) {
      item["c"] = 1;
    }
    if (c.disabled) {
      item["x"] = 1;
    }
    if (c.checkable) {
      item["ck"] = 1;
    }
    if (c.role == Role::Section || c.role == Role::Heading) {
      item["l"] = c.level;
    }
    if (c.role == Role::Combo) {
      item["v"] = finite(c.value);
      item["t"] = c.valueText;
    }
    if (c.closesWindow) {
      item["cw"] = 1;
    }
    if (c.role == Role::TextField) {
      item["t"] = c.valueText;
      if (c.multiline) {
        item["ml"] = 1;
      }
      if (c.readOnly) {
        item["ro"] = 1;
      }
    }
    if (c.role == Role::Slider || c.role == Role::Number) {
      item["v"] = finite(c.value);
      item["min"] = finite(c.min);
      item["max"] = finite(c.max);
      item["s"] = finite(c.step);
      item["t"] = c.valueText;
    }
    item["b"] = {finite(c.left), finite(c.top), finite(c.right), finite(c.bottom)};
    list.push_back(std::move(item));
  }
  // A label cut inside a UTF-8 sequence must not throw at the page.
  return list.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string visibleName(std::string_view label) {
  const std::size_t hidden = label.find("##");
  return std::string(label.substr(0, hidden));
}

}  // namespace lightlab::accessible
