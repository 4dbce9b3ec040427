#pragma once

#include <string>

namespace lightlab {

/// View ▸ Language: "As the system" (or "As the browser") first, then each
/// shipped language in its own name, checked where `language` is (a code,
/// or empty for the system's). Returns true when one was chosen.
bool languageMenu(std::string* language, bool inBrowser);

}  // namespace lightlab
