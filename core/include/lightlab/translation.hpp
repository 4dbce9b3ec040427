#pragma once

// What a user reads, in their language: GNU gettext catalogs (po/*.po, the
// format Poedit, Weblate and Launchpad edit), with the English text as the
// key. The catalogs are parsed here (no libintl: the web page has none, and
// switching language at once needs no process-wide locale); the app embeds
// po/*.po at build time and registers them (app/ui/translations.cpp).
//
// A message missing from the current language, fuzzy, or whose printf
// placeholders differ from the English falls back to the English, message
// by message: never an empty string, never a key, never a format that does
// not match its arguments.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace lightlab::i18n {

/// One entry of a .po file.
struct PoEntry {
  std::string context;  ///< msgctxt, or empty
  std::string id;       ///< msgid: the English
  std::string idPlural;
  std::vector<std::string> translations;  ///< msgstr, or msgstr[0], msgstr[1]...
  bool fuzzy = false;
  bool cFormat = false;  ///< "#, c-format": printf placeholders
  int line = 0;          ///< where its msgid is, from 1
};

/// A .po file as written: its entries (the header, msgid "", first if
/// present), in order; obsolete (#~) entries are left out.
struct PoFile {
  std::vector<PoEntry> entries;
  /// The header's fields ("Language", "Plural-Forms"...), by name.
  std::unordered_map<std::string, std::string> header;
};

/// Where a .po file does not parse, and what was expected there.
struct PoError {
  int line = 0;
  std::string message;
};

struct PoParse {
  std::optional<PoFile> file;
  std::optional<PoError> error;
};

/// Parses the text of a .po file (UTF-8). Strings are C-escaped as xgettext
/// writes them (\n \t \" \\ and octal); anything else is an error naming the line.
PoParse parsePo(std::string_view text);

/// The printf conversions of a format, in order, as they must match their
/// arguments ("%d", "%.2f", "%s"; "%%" is none): a translation must keep them.
std::vector<std::string> printfPlaceholders(std::string_view format);

/// The pseudo-locale's version of an English message, for testing layouts
/// and finding untranslated text: letters accented, 40 % longer, bracketed
/// ("[Ádd líght ~~~]"); printf conversions, "\n" and ImGui's "##id" suffix
/// kept as they are.
std::string pseudoTranslate(std::string_view english);

/// A language's messages, as the program looks them up.
class Catalog {
 public:
  Catalog() = default;
  /// The usable entries of `file` (translated, not fuzzy, placeholders as
  /// the English's); `rejected` counts those left out.
  static Catalog fromPo(const PoFile& file, int* rejected = nullptr);
  /// The pseudo-locale: every message made by pseudoTranslate, on demand.
  static Catalog pseudo();

  /// The translation of `english` (in `context`), or nullptr.
  const std::string* find(std::string_view context, std::string_view english) const;
  /// The form for `n` of a message with a plural (`singular` as its msgid), or nullptr.
  const std::string* findPlural(std::string_view singular, std::string_view plural, long n) const;
  std::size_t size() const { return m_messages.size(); }
  /// Every translation, one after another.
  std::string text() const;

 private:
  struct Message {
    std::vector<std::string> forms;
  };
  enum class PluralRule { One, NotOne };  // nplurals=1 (Chinese); nplurals=2 plural=(n != 1)
  static std::string key(std::string_view context, std::string_view english);
  std::unordered_map<std::string, Message> m_messages;
  PluralRule m_plural = PluralRule::NotOne;
  bool m_pseudo = false;
  mutable std::unordered_map<std::string, std::string> m_made;  // the pseudo-locale's, made once each
};

/// A language LightLab can speak: its code ("es", "zh_CN"), its own name
/// ("Español"), and its catalog.
struct Language {
  std::string code;
  std::string name;
  Catalog catalog;
};

/// Registers `languages` beside English (which needs no catalog). Called
/// once at start, before any tr(); the program calls useShippedLanguages().
void setLanguages(std::vector<Language> languages);

/// A shipped catalog's text (po/CODE.po), embedded at build time.
struct EmbeddedFile {
  std::string_view name;  ///< "es.po"
  std::string_view contents;
};
std::span<const EmbeddedFile> shippedCatalogFiles();

/// Registers the shipped catalogs (each named by its header's
/// X-Language-Name) and the pseudo-locale ("pseudo"). Returns what went
/// wrong, one line each ("po/de.po:12: ..."): a catalog that does not parse
/// is left out, the others are used.
std::vector<std::string> useShippedLanguages();
/// The registered languages, English first (its catalog empty).
std::span<const Language> languages();

/// The language whose catalog tr() reads: a registered code, or "en" for
/// English. Unknown codes leave it as it was and return false. Not thread
/// safe: called between frames, on the thread that draws.
bool useLanguage(std::string_view code);
const std::string& currentLanguage();
/// Every translation of the current language, one after another: the
/// characters a font must have for it (empty for English).
std::string currentLanguageText();
/// A counter that changes whenever the language does (for caches of translated text).
int languageGeneration();

/// The best of the registered languages for what a user asked for, in
/// order ("es_ES.UTF-8", "de-AT", "zh-Hans-CN", "fr"): the first that
/// matches exactly or by its language part, else "en".
std::string chooseLanguage(std::span<const std::string> wanted);

/// `english` in the current language (a pointer valid until the language
/// changes), or `english` itself. The extractor (scripts/update-translations.sh)
/// finds the messages as tr("..."), trc("context", "..."), trn("...", "...", n).
const char* tr(const char* english);
const char* trc(const char* context, const char* english);
const char* trn(const char* singular, const char* plural, long n);
/// Marks a message for the extractor without translating it here (a table
/// of English read before any language is chosen); tr() it where it is shown.
constexpr const char* trNoop(const char* english) {
  return english;
}

}  // namespace lightlab::i18n
