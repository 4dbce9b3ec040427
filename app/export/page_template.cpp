#include "export/page_template.hpp"

#include <vector>

namespace lightlab {

namespace {

struct OpenIf {
  bool outerKept;  // the lines around this @if are kept
  bool condition;
  bool inElse = false;
};

std::string_view trimmed(std::string_view line) {
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = line.find_last_not_of(" \t\r");
  return line.substr(first, last - first + 1);
}

// `line` with each ${NAME} replaced, or an error naming the first unknown one.
bool substitute(std::string_view line, const TemplateValues& values, std::string& out, std::string& error) {
  std::size_t at = 0;
  while (true) {
    const auto open = line.find("${", at);
    if (open == std::string_view::npos) {
      out += line.substr(at);
      return true;
    }
    const auto close = line.find('}', open);
    if (close == std::string_view::npos) {
      error = "'${' without its '}'";
      return false;
    }
    const std::string_view name = line.substr(open + 2, close - open - 2);
    const auto value = values.text.find(name);
    if (value == values.text.end()) {
      error = "no value named " + std::string(name);
      return false;
    }
    out += line.substr(at, open - at);
    out += value->second;
    at = close + 1;
  }
}

}  // namespace

ExpandedTemplate expandTemplate(std::string_view name, std::string_view text, const TemplateValues& values) {
  ExpandedTemplate result;
  std::vector<OpenIf> open;
  int lineNumber = 0;
  const auto fail = [&](const std::string& what) {
    result.text.clear();
    result.error = std::string(name) + ":" + std::to_string(lineNumber) + ": " + what;
    return result;
  };
  const auto kept = [&] {
    return open.empty() || (open.back().outerKept && open.back().condition != open.back().inElse);
  };
  std::size_t at = 0;
  while (at < text.size()) {
    auto end = text.find('\n', at);
    const bool lastLine = end == std::string_view::npos;
    if (lastLine) {
      end = text.size();
    }
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    ++lineNumber;
    const std::string_view mark = trimmed(line);
    if (mark.starts_with("@if ")) {
      std::string_view flag = trimmed(mark.substr(4));
      const bool negated = flag.starts_with('!');
      if (negated) {
        flag.remove_prefix(1);
      }
      const auto found = values.flags.find(flag);
      if (found == values.flags.end()) {
        return fail("no flag named " + std::string(flag));
      }
      open.push_back({kept(), found->second != negated});
    } else if (mark == "@else") {
      if (open.empty() || open.back().inElse) {
        return fail("@else without its @if");
      }
      open.back().inElse = true;
    } else if (mark == "@endif") {
      if (open.empty()) {
        return fail("@endif without its @if");
      }
      open.pop_back();
    } else if (kept()) {
      std::string error;
      if (!substitute(line, values, result.text, error)) {
        return fail(error);
      }
      if (!lastLine) {
        result.text += '\n';
      }
    }
  }
  if (!open.empty()) {
    return fail("@if not closed by @endif");
  }
  return result;
}

}  // namespace lightlab
