#include "lightlab/translation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>

namespace lightlab::i18n {

namespace {

// --- .po text ------------------------------------------------------------------

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// A quoted C string as xgettext writes one: "...", with its escapes.
std::optional<std::string> unquote(std::string_view s, std::string* problem) {
  s = trimmed(s);
  if (s.size() < 2 || s.front() != '"' || s.back() != '"') {
    *problem = "expected a string in double quotes";
    return std::nullopt;
  }
  s = s.substr(1, s.size() - 2);
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '"') {
      *problem = "a double quote inside a string must be written \\\"";
      return std::nullopt;
    }
    if (c != '\\') {
      out += c;
      continue;
    }
    if (++i == s.size()) {
      *problem = "a backslash at the end of a string";
      return std::nullopt;
    }
    switch (s[i]) {
      case 'n': out += '\n'; break;
      case 't': out += '\t'; break;
      case 'r': out += '\r'; break;
      case 'a': out += '\a'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'v': out += '\v'; break;
      case '"': out += '"'; break;
      case '\\': out += '\\'; break;
      default:
        if (s[i] >= '0' && s[i] <= '7') {
          int value = 0;
          int digits = 0;
          for (; digits < 3 && i < s.size() && s[i] >= '0' && s[i] <= '7'; ++digits, ++i) {
            value = value * 8 + (s[i] - '0');
          }
          --i;
          out += static_cast<char>(value);
        } else {
          *problem = std::string("unknown escape \\") + s[i];
          return std::nullopt;
        }
    }
  }
  return out;
}

// "Name: value\n" lines of the header entry.
std::unordered_map<std::string, std::string> headerFields(std::string_view text) {
  std::unordered_map<std::string, std::string> fields;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    if (const std::size_t colon = line.find(':'); colon != std::string_view::npos) {
      fields.emplace(std::string(trimmed(line.substr(0, colon))), std::string(trimmed(line.substr(colon + 1))));
    }
    if (end == std::string_view::npos) {
      break;
    }
    text.remove_prefix(end + 1);
  }
  return fields;
}

}  // namespace

PoParse parsePo(std::string_view text) {
  PoFile file;
  PoEntry entry;
  bool started = false;     // the entry has a keyword
  bool flagsFuzzy = false;  // "#, fuzzy" before the entry's keywords
  bool flagsCFormat = false;
  std::string* appending = nullptr;  // the string a continuation line goes on
  enum class Seen { None, Context, Id, IdPlural, Str } seen = Seen::None;
  int lineNumber = 0;
  auto fail = [&](std::string message) {
    PoParse result;
    result.error = PoError{lineNumber, std::move(message)};
    return result;
  };
  auto finish = [&]() -> std::optional<std::string> {
    if (!started) {
      return std::nullopt;
    }
    if (seen != Seen::Str) {
      return std::string("an entry without its msgstr");
    }
    entry.fuzzy = flagsFuzzy;
    entry.cFormat = flagsCFormat;
    file.entries.push_back(std::move(entry));
    entry = PoEntry{};
    started = false;
    flagsFuzzy = flagsCFormat = false;
    seen = Seen::None;
    appending = nullptr;
    return std::nullopt;
  };

  while (!text.empty()) {
    ++lineNumber;
    const std::size_t end = text.find('\n');
    const std::string_view line = trimmed(text.substr(0, end));
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (line.empty()) {
      appending = nullptr;
      continue;
    }
    if (line.front() == '#') {
      if (line.starts_with("#~")) {
        continue;  // obsolete: kept for translators, not used
      }
      if (seen == Seen::Str) {
        if (auto problem = finish()) {
          return fail(*problem);
        }
      }
      if (line.starts_with("#,")) {
        flagsFuzzy = flagsFuzzy || line.find("fuzzy") != std::string_view::npos;
        flagsCFormat = flagsCFormat || (line.find("c-format") != std::string_view::npos &&
                                        line.find("no-c-format") == std::string_view::npos);
      }
      continue;
    }
    if (line.front() == '"') {
      if (!appending) {
        return fail("a string that continues nothing (expected msgctxt, msgid or msgstr before it)");
      }
      std::string problem;
      auto more = unquote(line, &problem);
      if (!more) {
        return fail(problem);
      }
      *appending += *more;
      continue;
    }
    const std::size_t space = line.find_first_of(" \t");
    const std::string_view keyword = line.substr(0, space);
    const std::string_view rest = space == std::string_view::npos ? std::string_view() : line.substr(space);
    std::string problem;
    auto value = unquote(rest, &problem);
    if (!value) {
      return fail(std::string(keyword) + ": " + problem);
    }
    if (keyword == "msgctxt" || (keyword == "msgid" && seen != Seen::Context)) {
      if (auto p = finish()) {
        return fail(*p);
      }
    }
    if (keyword == "msgctxt") {
      started = true;
      seen = Seen::Context;
      entry.context = std::move(*value);
      appending = &entry.context;
    } else if (keyword == "msgid") {
      started = true;
      seen = Seen::Id;
      entry.line = lineNumber;
      entry.id = std::move(*value);
      appending = &entry.id;
    } else if (keyword == "msgid_plural") {
      if (seen != Seen::Id) {
        return fail("msgid_plural without its msgid before it");
      }
      seen = Seen::IdPlural;
      entry.idPlural = std::move(*value);
      appending = &entry.idPlural;
    } else if (keyword == "msgstr" || keyword.starts_with("msgstr[")) {
      if (seen != Seen::Id && seen != Seen::IdPlural && seen != Seen::Str) {
        return fail("msgstr without its msgid before it");
      }
      std::size_t index = 0;
      if (keyword != "msgstr") {
        const std::string_view digits = keyword.substr(7, keyword.size() - 8);
        if (keyword.back() != ']' || digits.empty() ||
            !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) {
          return fail("expected msgstr[N] with N a number");
        }
        index = static_cast<std::size_t>(std::stoul(std::string(digits)));
      }
      if (index != entry.translations.size()) {
        return fail("msgstr[" + std::to_string(index) + "] out of order (expected msgstr[" +
                    std::to_string(entry.translations.size()) + "])");
      }
      seen = Seen::Str;
      entry.translations.push_back(std::move(*value));
      appending = &entry.translations.back();
    } else {
      return fail("unknown keyword \"" + std::string(keyword) + "\" (expected msgctxt, msgid, msgid_plural or msgstr)");
    }
  }
  if (auto problem = finish()) {
    return fail(*problem);
  }
  for (const PoEntry& e : file.entries) {
    if (e.id.empty() && e.context.empty() && !e.translations.empty()) {
      file.header = headerFields(e.translations.front());
    }
  }
  PoParse result;
  result.file = std::move(file);
  return result;
}

std::vector<std::string> printfPlaceholders(std::string_view format) {
  std::vector<std::string> found;
  for (std::size_t i = 0; i < format.size(); ++i) {
    if (format[i] != '%') {
      continue;
    }
    std::size_t j = i + 1;
    if (j < format.size() && format[j] == '%') {
      i = j;
      continue;
    }
    // Flags, width, precision, length, then the conversion.
    while (j < format.size() &&
           std::string_view("-+ #0123456789.*'hlLqjzt").find(format[j]) != std::string_view::npos) {
      ++j;
    }
    if (j < format.size()) {
      found.emplace_back(format.substr(i, j - i + 1));
    }
    i = j;
  }
  return found;
}

std::string pseudoTranslate(std::string_view english) {
  // ImGui's ID part ("##light3") is not shown: kept as it is.
  const std::size_t idAt = english.find("##");
  const std::string_view shown = english.substr(0, idAt);
  const std::string_view id = idAt == std::string_view::npos ? std::string_view() : english.substr(idAt);
  // Latin-1's accented letters: the glyphs every font LightLab draws with has
  // (Dear ImGui's default ranges), so a "?" on screen is a real missing glyph.
  static constexpr std::string_view kPlain = "aceinouyACEINOUY";
  static constexpr const char* kAccented[] = {"á", "ç", "é", "í", "ñ", "ó", "ú", "ý",
                                              "Á", "Ç", "É", "Í", "Ñ", "Ó", "Ú", "Ý"};
  std::string out = "[";
  std::size_t letters = 0;
  for (std::size_t i = 0; i < shown.size(); ++i) {
    const char c = shown[i];
    if (c == '%') {  // a conversion, whole
      const std::size_t start = i;
      ++i;
      while (i < shown.size() &&
             std::string_view("-+ #0123456789.*'hlLqjzt").find(shown[i]) != std::string_view::npos) {
        ++i;
      }
      out.append(shown.substr(start, i - start + 1));
      continue;
    }
    if (c == '\n') {
      out += c;
      continue;
    }
    const std::size_t k = kPlain.find(c);
    out += k == std::string_view::npos ? std::string(1, c) : std::string(kAccented[k]);
    ++letters;
  }
  // 40 % longer, in characters the reader sees.
  const auto padding = static_cast<std::size_t>(std::ceil(static_cast<double>(letters) * 0.4));
  if (padding > 0) {
    out += ' ';
    out.append(padding > 1 ? padding - 1 : 0, '~');
  }
  out += ']';
  out.append(id);
  return out;
}

// --- catalogs --------------------------------------------------------------------

std::string Catalog::key(std::string_view context, std::string_view english) {
  std::string k(context);
  k += '\x04';  // as gettext's .mo files join a context to its message
  k += english;
  return k;
}

Catalog Catalog::fromPo(const PoFile& file, int* rejected) {
  Catalog c;
  if (auto it = file.header.find("Plural-Forms"); it != file.header.end()) {
    std::string rule;
    std::remove_copy_if(it->second.begin(), it->second.end(), std::back_inserter(rule),
                        [](char ch) { return ch == ' '; });
    c.m_plural = rule.find("nplurals=1") != std::string::npos ? PluralRule::One : PluralRule::NotOne;
  }
  int left = 0;
  for (const PoEntry& e : file.entries) {
    if (e.id.empty()) {
      continue;  // the header
    }
    const bool translated = !e.translations.empty() && std::all_of(e.translations.begin(), e.translations.end(),
                                                                   [](const std::string& t) { return !t.empty(); });
    bool placeholdersKept = true;
    if (translated) {
      const auto english = printfPlaceholders(e.id);
      for (std::size_t i = 0; i < e.translations.size(); ++i) {
        // A plural's forms may leave out the count (Chinese "一个" for 1), never change a conversion.
        const auto theirs = printfPlaceholders(e.translations[i]);
        const auto wanted = e.idPlural.empty() || i == 0 ? english : printfPlaceholders(e.idPlural);
        placeholdersKept = placeholdersKept && theirs == wanted;
      }
    }
    if (!translated || e.fuzzy || !placeholdersKept) {
      ++left;
      continue;
    }
    c.m_messages[key(e.context, e.id)] = Message{e.translations};
  }
  if (rejected) {
    *rejected = left;
  }
  return c;
}

std::string Catalog::text() const {
  std::string all;
  for (const auto& [key, message] : m_messages) {
    for (const std::string& form : message.forms) {
      all += form;
    }
  }
  return all;
}

Catalog Catalog::pseudo() {
  Catalog c;
  c.m_pseudo = true;
  return c;
}

const std::string* Catalog::find(std::string_view context, std::string_view english) const {
  if (m_pseudo) {
    const std::string k = key(context, english);
    auto it = m_made.find(k);
    if (it == m_made.end()) {
      it = m_made.emplace(k, pseudoTranslate(english)).first;
    }
    return &it->second;
  }
  const auto it = m_messages.find(key(context, english));
  return it == m_messages.end() || it->second.forms.empty() ? nullptr : &it->second.forms.front();
}

const std::string* Catalog::findPlural(std::string_view singular, std::string_view plural, long n) const {
  if (m_pseudo) {
    return find("", n == 1 ? singular : plural);
  }
  const auto it = m_messages.find(key("", singular));
  if (it == m_messages.end()) {
    return nullptr;
  }
  const std::size_t form = m_plural == PluralRule::One ? 0 : (n != 1 ? 1 : 0);
  return form < it->second.forms.size() ? &it->second.forms[form] : nullptr;
}

// --- the language in use ------------------------------------------------------------

namespace {

struct Registry {
  std::vector<Language> languages{Language{"en", "English", Catalog()}};
  std::size_t current = 0;
  int generation = 0;
};

Registry& registry() {
  static Registry r;
  return r;
}

std::string lowered(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// "es_ES.UTF-8@euro", "de-AT", "zh-Hans-CN" → language and region, lower
// case, '-' as '_': "es_es", "de_at", "zh_cn" (a script such as Hans is
// Simplified Chinese's, as zh_CN is).
std::string normalised(std::string_view asked) {
  asked = asked.substr(0, asked.find_first_of(".@"));
  std::string out = lowered(asked);
  std::replace(out.begin(), out.end(), '-', '_');
  if (out.starts_with("zh_hans")) {
    out = "zh_cn";
  } else if (out.starts_with("zh_hant")) {
    out = "zh_tw";
  }
  return out;
}

}  // namespace

void setLanguages(std::vector<Language> languages) {
  Registry& r = registry();
  r.languages.resize(1);
  for (Language& l : languages) {
    if (l.code != "en") {
      r.languages.push_back(std::move(l));
    }
  }
  r.current = 0;
  ++r.generation;
}

std::span<const Language> languages() {
  return registry().languages;
}

bool useLanguage(std::string_view code) {
  Registry& r = registry();
  for (std::size_t i = 0; i < r.languages.size(); ++i) {
    if (r.languages[i].code == code) {
      if (i != r.current) {
        r.current = i;
        ++r.generation;
      }
      return true;
    }
  }
  return false;
}

const std::string& currentLanguage() {
  const Registry& r = registry();
  return r.languages[r.current].code;
}

std::string currentLanguageText() {
  const Registry& r = registry();
  return r.languages[r.current].catalog.text();
}

int languageGeneration() {
  return registry().generation;
}

std::string chooseLanguage(std::span<const std::string> wanted) {
  const auto& shipped = registry().languages;
  for (const std::string& w : wanted) {
    const std::string asked = normalised(w);
    if (asked.empty() || asked == "c" || asked == "posix") {
      continue;
    }
    for (const Language& l : shipped) {
      if (normalised(l.code) == asked) {
        return l.code;
      }
    }
    const std::string language = asked.substr(0, asked.find('_'));
    for (const Language& l : shipped) {
      const std::string theirs = normalised(l.code);
      if (theirs.substr(0, theirs.find('_')) == language) {
        return l.code;
      }
    }
  }
  return "en";
}

const char* tr(const char* english) {
  return trc("", english);
}

const char* trc(const char* context, const char* english) {
  const Registry& r = registry();
  if (r.current == 0 || !english || !*english) {
    return english;
  }
  const std::string* t = r.languages[r.current].catalog.find(context, english);
  return t ? t->c_str() : english;
}

const char* trn(const char* singular, const char* plural, long n) {
  const Registry& r = registry();
  if (r.current != 0) {
    if (const std::string* t = r.languages[r.current].catalog.findPlural(singular, plural, n)) {
      return t->c_str();
    }
  }
  return n == 1 ? singular : plural;
}

}  // namespace lightlab::i18n
