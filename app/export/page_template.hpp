#pragma once

// The specialiser of an exported page's template files
// (shaders/webgl_export/): the page a student reads holds only the code its
// scene uses, so the choices are made here, before the text is written, and
// never by a preprocessor branch in the page itself.
//
// A template is text with two kinds of marks:
//   a line `@if NAME` or `@if !NAME`, a line `@else`, a line `@endif`
//       (leading spaces allowed; they nest): the lines between are kept only
//       where the flag NAME is set (or, with `!`, not set);
//   `${NAME}` anywhere in a kept line: replaced by the value NAME.
// The marks' own lines are dropped. A substituted value is not expanded again.

#include <map>
#include <string>
#include <string_view>

namespace lightlab {

struct TemplateValues {
  std::map<std::string, bool, std::less<>> flags;
  std::map<std::string, std::string, std::less<>> text;
};

struct ExpandedTemplate {
  std::string text;
  /// Empty, or "page.html:12: no value named TITLE" (the template's name,
  /// its line, what is wrong): an unknown flag or value, an @else or @endif
  /// without its @if, an @if never closed.
  std::string error;
  bool ok() const { return error.empty(); }
};

/// `text` (named `name` in errors) with its marks resolved by `values`.
ExpandedTemplate expandTemplate(std::string_view name, std::string_view text, const TemplateValues& values);

}  // namespace lightlab
