#pragma once

// The texts of lessons, exercises and challenges in the reader's language.
//
// A lecturer's file may give any text a student reads (a step's title and
// notes, a task, a hint...) as a string or as an object of languages,
// {"en": "…", "es": "…", "zh_CN": "…"} (docs/lesson-format.md): the "en"
// text is the field's value, the others are its translations. The built-ins
// are written in English only; their texts are messages of the shipped
// catalogs (scripts/update-translations.sh extracts them from the JSON).
//
// A text is shown, in the current language (i18n::currentLanguage()), as
//   1. the file's own translation for that language ("zh_CN"),
//   2. else its own for the language part ("zh"),
//   3. else the catalogs' (i18n::tr of the English: the built-ins' route),
//   4. else the English.

#include <map>
#include <span>
#include <string>
#include <string_view>

namespace lightlab {

/// A text's translations as a file gives them: language code → text. The
/// English is not among them (it is the field's own value).
using TextTranslations = std::map<std::string, std::string, std::less<>>;

/// The codes a file may give a text in: "en", each shipped catalog's
/// ("es", "de", "zh_CN") and the language part of those with a region
/// ("zh"), in that order.
std::span<const std::string> textLanguageCodes();

/// "es", "de", "zh_CN", "zh" (or "en"): is it one of textLanguageCodes()?
bool isTextLanguageCode(std::string_view code);

/// `text` in the current language, by the order above.
std::string shownText(std::string_view text, const TextTranslations& own);

/// The same for a text whose translations are not at hand (a panel holds
/// the step's title, not the step): those remembered for it by
/// rememberTranslations, else the catalogs', else `text`.
std::string shownText(std::string_view text);

/// Remembers a file's translations of `text` for shownText(text): the
/// lesson and exercise readers call it for each text they read with
/// translations, so that what the viewer shows follows the language the
/// moment it changes. The last file read wins for the same English text.
/// Thread safe.
void rememberTranslations(std::string_view text, const TextTranslations& own);

}  // namespace lightlab
