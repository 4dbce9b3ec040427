#include "window/input.hpp"

#include <array>
#include <cctype>
#include <string>
#include <utility>

namespace lightlab {

namespace {

// "+" and "-" rather than words: Help reads "Ctrl+-" less well than "-",
// and no chord here joins them to a modifier.
constexpr std::array<std::pair<Key, const char*>, 30> kKeyNames{{
    {Key::Tab, "Tab"},   {Key::Escape, "Esc"},    {Key::Home, "Home"},
    {Key::End, "End"},   {Key::PageUp, "PageUp"}, {Key::PageDown, "PageDown"},
    {Key::Left, "Left"}, {Key::Right, "Right"},   {Key::Up, "Up"},
    {Key::Down, "Down"}, {Key::Space, "Space"},   {Key::Backspace, "Backspace"},
    {Key::Plus, "+"},    {Key::Minus, "-"},       {Key::F1, "F1"},
    {Key::F5, "F5"},     {Key::F6, "F6"},         {Key::F9, "F9"},
    {Key::F11, "F11"},   {Key::F12, "F12"},       {Key::E, "E"},
    {Key::F, "F"},       {Key::L, "L"},           {Key::N, "N"},
    {Key::O, "O"},       {Key::Q, "Q"},           {Key::R, "R"},
    {Key::S, "S"},       {Key::Y, "Y"},           {Key::Z, "Z"},
}};

std::string lower(std::string s) {
  for (char& c : s) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

}  // namespace

const char* keyName(Key key) {
  for (const auto& [k, name] : kKeyNames) {
    if (k == key) {
      return name;
    }
  }
  return "?";
}

KeyEvent parseKeyChord(const char* text) {
  KeyEvent event;
  std::string rest = text ? text : "";
  while (true) {
    const std::size_t plus = rest.find('+');
    if (plus == std::string::npos || plus + 1 == rest.size()) {
      break;
    }
    const std::string mod = lower(rest.substr(0, plus));
    if (mod == "ctrl" || mod == "control") {
      event.mods.ctrl = true;
    } else if (mod == "shift") {
      event.mods.shift = true;
    } else if (mod == "alt") {
      event.mods.alt = true;
    } else {
      return {};
    }
    rest = rest.substr(plus + 1);
  }
  const std::string name = lower(rest);
  for (const auto& [k, keyText] : kKeyNames) {
    if (lower(keyText) == name || (k == Key::Escape && name == "escape")) {
      event.key = k;
      return event;
    }
  }
  return {};
}

}  // namespace lightlab
