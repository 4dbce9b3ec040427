#include "viewer/script.hpp"

#include "ui/notices.hpp"
#include "window/input.hpp"

#include <fstream>

namespace lightlab {

namespace {

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) {
    return {};
  }
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::optional<std::vector<ScriptCommand>> loadScript(const std::filesystem::path& path, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path.string() + ": cannot read the script";
    return std::nullopt;
  }
  std::vector<ScriptCommand> commands;
  std::string raw;
  int lineNumber = 0;
  while (std::getline(in, raw)) {
    ++lineNumber;
    const std::size_t hash = raw.find('#');
    const std::string line = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (line.empty()) {
      continue;
    }
    const std::size_t space = line.find_first_of(" \t");
    const std::string word = line.substr(0, space);
    const std::string argument = space == std::string::npos ? std::string() : trim(line.substr(space));
    const std::string where = path.string() + ":" + std::to_string(lineNumber) + ": ";
    ScriptCommand c;
    c.argument = argument;
    c.line = lineNumber;
    if (word == "key") {
      c.kind = ScriptCommand::Kind::Key;
      if (parseKeyChord(argument.c_str()).key == Key::Unknown) {
        *error = where + "unknown key '" + argument + "'";
        return std::nullopt;
      }
    } else if (word == "set") {
      c.kind = ScriptCommand::Kind::Set;
      if (argument.find('=') == std::string::npos) {
        *error = where + "expected set key.path=value";
        return std::nullopt;
      }
    } else if (word == "open" || word == "drop") {
      c.kind = word == "open" ? ScriptCommand::Kind::Open : ScriptCommand::Kind::Drop;
      if (argument.empty()) {
        *error = where + "expected " + word + " FILE";
        return std::nullopt;
      }
    } else if (word == "frames" || word == "sleep") {
      c.kind = word == "frames" ? ScriptCommand::Kind::Frames : ScriptCommand::Kind::Sleep;
      try {
        std::size_t used = 0;
        const double v = std::stod(argument, &used);
        if (used != argument.size() || v < 0) {
          throw std::invalid_argument("negative");
        }
      } catch (const std::exception&) {
        *error = where + "expected a number after " + word;
        return std::nullopt;
      }
    } else if (word == "teach") {
      c.kind = ScriptCommand::Kind::Teach;
      if (argument.empty()) {
        *error = where + "expected teach WHAT [VALUE]";
        return std::nullopt;
      }
    } else if (word == "quit") {
      c.kind = ScriptCommand::Kind::Quit;
    } else if (word == "export-animation") {
      c.kind = ScriptCommand::Kind::ExportAnimation;
      if (argument.empty()) {
        *error = where + "expected export-animation SPEC FRAMES FPS OUT [WxH]";
        return std::nullopt;
      }
    } else if (word == "cancel-export") {
      c.kind = ScriptCommand::Kind::CancelExport;
    } else if (word == "check-layout") {
      c.kind = ScriptCommand::Kind::CheckLayout;
      if (argument.empty()) {
        *error = where + "expected check-layout FILE";
        return std::nullopt;
      }
    } else {
      *error = where + "unknown command '" + word +
               "' (key, set, open, drop, frames, sleep, quit, teach, export-animation, cancel-export, check-layout)";
      return std::nullopt;
    }
    commands.push_back(c);
  }
  return commands;
}

bool ScriptRunner::step(bool ready, double now, const Hands& hands, Notices& notices) {
  if (!running() || !ready) {
    return false;
  }
  if (m_framesLeft > 0) {
    --m_framesLeft;
    return false;
  }
  if (now < m_sleepUntil) {
    return false;
  }
  const ScriptCommand& c = m_commands[m_next++];
  const std::string where = m_fileName + ":" + std::to_string(c.line);
  std::optional<std::string> problem;
  switch (c.kind) {
    case ScriptCommand::Kind::Key: hands.key(parseKeyChord(c.argument.c_str())); break;
    case ScriptCommand::Kind::Set: problem = hands.set(c.argument); break;
    case ScriptCommand::Kind::Open: hands.open(c.argument); break;
    case ScriptCommand::Kind::Drop: hands.drop(c.argument); break;
    case ScriptCommand::Kind::Frames: m_framesLeft = static_cast<int>(std::stod(c.argument)); break;
    case ScriptCommand::Kind::Sleep: m_sleepUntil = now + std::stod(c.argument); break;
    case ScriptCommand::Kind::Quit: hands.quit(); break;
    case ScriptCommand::Kind::Teach: problem = hands.teach(c.argument); break;
    case ScriptCommand::Kind::ExportAnimation: problem = hands.exportAnimation(c.argument); break;
    case ScriptCommand::Kind::CancelExport: hands.cancelExport(); break;
    case ScriptCommand::Kind::CheckLayout: hands.checkLayout(c.argument); break;
  }
  if (problem) {
    notices.error(where + ": " + *problem, now);
  }
  return true;
}

}  // namespace lightlab
