#pragma once

// What every reader of a LightLab JSON file (scenes, lessons, exercises)
// shares: the error list with key paths, finding keys, refusing unknown
// ones, and the words for a value's type and a parse error's place. Internal
// to core: each file format keeps its own reader class built on this one.

#include "lightlab/scene_json.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lightlab::json_reader {

/// "a string", "an array", … for a message "expected X, got <typeName>".
template <typename Json>
const char* typeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

/// The 1-based line and column of byte `byte` of `text`.
inline std::pair<std::size_t, std::size_t> lineAndColumn(std::string_view text, std::size_t byte) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

/// "camera.eye" from "camera" and "eye"; "eye" from "" and "eye".
inline std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}
/// "lights[2]" from "lights" and 2.
inline std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

/// The base of a format's reader: every problem is collected with its key
/// path (nothing is silently ignored) so one run reports them all.
template <typename Json>
class Reader {
 public:
  explicit Reader(std::string source) : m_source(std::move(source)) {}

  std::vector<SceneError> takeErrors() { return std::move(m_errors); }
  bool hasErrors() const { return !m_errors.empty(); }
  /// How many errors were found so far: where a part's own begin.
  std::size_t errorCount() const { return m_errors.size(); }

 protected:
  void error(const std::string& path, std::string message) {
    m_errors.push_back(SceneError{m_source, path, std::move(message)});
  }

  static const Json* find(const Json& obj, const char* key) {
    const auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  /// False (with an error) when `j` is not an object; an error for each of
  /// its keys not in `keys`.
  bool expectObject(const Json& j, const std::string& path, std::initializer_list<std::string_view> keys) {
    if (!j.is_object()) {
      error(path, std::string("expected an object, got ") + typeName(j));
      return false;
    }
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (std::string_view k : keys) {
        known = known || key == k;
      }
      if (!known) {
        std::string list;
        for (std::string_view k : keys) {
          list += (list.empty() ? "" : ", ") + std::string(k);
        }
        error(join(path, key), "unknown key (expected one of: " + list + ")");
      }
    }
    return true;
  }

  bool readString(const Json& j, const std::string& path, std::string& out) {
    if (!j.is_string()) {
      error(path, std::string("expected a string, got ") + typeName(j));
      return false;
    }
    out = j.template get<std::string>();
    return true;
  }

  bool readBool(const Json& j, const std::string& path, bool& out) {
    if (!j.is_boolean()) {
      error(path, std::string("expected true or false, got ") + typeName(j));
      return false;
    }
    out = j.template get<bool>();
    return true;
  }

  const std::string& source() const { return m_source; }

 private:
  std::string m_source;
  std::vector<SceneError> m_errors;
};

}  // namespace lightlab::json_reader
