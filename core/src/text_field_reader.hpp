#pragma once

// A text a student reads (a title, notes, a task, a hint, a label), as the
// lesson and exercise formats give one: a string, or an object of
// languages whose "en" is the text and whose other keys are its
// translations (lightlab/text_translations.hpp). Internal to core.

#include "lightlab/text_translations.hpp"

#include "json_reader.hpp"

#include <string>

namespace lightlab::json_reader {

inline std::string textLanguageList() {
  std::string list;
  for (const std::string& code : textLanguageCodes()) {
    list += (list.empty() ? "\"" : ", \"") + code + "\"";
  }
  return list;
}

/// Reads the text at `path` into `out` (the English) and `translations`,
/// reporting each problem through `error(path, message)`; false when the
/// text could not be read. The translations are remembered for the
/// viewer's panels (rememberTranslations).
template <typename Json, typename Error>
bool readText(const Json& j, const std::string& path, std::string& out, TextTranslations& translations, Error&& error) {
  translations.clear();
  if (j.is_string()) {
    out = j.template get<std::string>();
    return true;
  }
  if (!j.is_object()) {
    error(path,
          std::string(R"(expected a string, or an object of languages ({"en": "…", "es": "…"}), got )") + typeName(j));
    return false;
  }
  bool ok = true;
  bool haveEnglish = false;
  for (const auto& [code, value] : j.items()) {
    const std::string where = join(path, code);
    if (!isTextLanguageCode(code)) {
      error(where, "unknown language code (expected one of " + textLanguageList() + ")");
      ok = false;
      continue;
    }
    if (!value.is_string()) {
      error(where, "expected the text in \"" + code + "\" (a string), got " + typeName(value));
      ok = false;
      continue;
    }
    if (code == "en") {
      out = value.template get<std::string>();
      haveEnglish = true;
    } else {
      translations[code] = value.template get<std::string>();
    }
  }
  if (!haveEnglish && ok) {
    error(join(path, "en"),
          "expected the English text (\"en\": a string): it is shown in every language the object leaves out");
    ok = false;
  }
  if (ok) {
    rememberTranslations(out, translations);
  }
  return ok;
}

/// The text as a file writes it: the string, or the object of languages.
template <typename Json>
Json textToJson(const std::string& text, const TextTranslations& translations) {
  if (translations.empty()) {
    return Json(text);
  }
  Json j = Json::object();
  j["en"] = text;
  for (const auto& [code, t] : translations) {
    j[code] = t;
  }
  return j;
}

}  // namespace lightlab::json_reader
