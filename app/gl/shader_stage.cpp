#include "gl/shader_stage.hpp"

#include <regex>
#include <sstream>

namespace lightlab {

std::string mapCompileLog(std::string_view log, const std::vector<std::string>& fileNames) {
  // Mesa: "0:12(5): error: ..."; others: "ERROR: 0:12: ...". Map both.
  static const std::regex location(R"((\d+):(\d+)(?:\((\d+)\))?)");
  std::string out;
  std::istringstream lines{std::string(log)};
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_search(line, m, location)) {
      const std::size_t file = std::stoul(m[1].str());
      if (file < fileNames.size()) {
        std::string where = fileNames[file] + ":" + m[2].str();
        if (m[3].matched) {
          where += ":" + m[3].str();
        }
        line = m.prefix().str() + where + m.suffix().str();
      }
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace lightlab
