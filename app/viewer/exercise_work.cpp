#include "viewer/exercise_work.hpp"

#include "io/atomic_file.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/translation.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace lightlab {

namespace fs = std::filesystem;
using i18n::tr;

namespace {

bool plainNameCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
}

// FNV-1a: the same file name on every run and every build (std::hash
// promises neither).
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::optional<std::string> writeIntoFolder(const fs::path& path, std::string_view text) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  if (ec) {
    return formatted(tr("cannot create %s: %s"), path.parent_path().c_str(), ec.message().c_str());
  }
  return writeTextAtomically(path, text);
}

}  // namespace

ExerciseWork ExerciseWork::open(const fs::path& folder, const std::string& key, std::string stub,
                                std::string* problem) {
  ExerciseWork w;
  w.m_file = folder / (key + ".glsl");
  w.m_stub = std::move(stub);
  w.m_text = w.m_stub;
  std::error_code ec;
  if (!fs::exists(w.m_file, ec)) {
    if (ec && problem) {
      *problem =
          formatted(tr("Your work in %s cannot be looked at (%s); the stub is shown and that file is left alone"),
                    w.m_file.c_str(), ec.message().c_str());
      w.m_readOnly = true;
    }
    return w;
  }
  std::ifstream in(w.m_file, std::ios::binary);
  std::ostringstream text;
  if (in) {
    text << in.rdbuf();
  }
  if (!in || in.bad()) {
    if (problem) {
      *problem = formatted(tr("Your work in %s cannot be read; the stub is shown and that file is left alone (copy it "
                              "somewhere to keep it)"),
                           w.m_file.c_str());
    }
    w.m_readOnly = true;
    return w;
  }
  w.m_text = text.str();
  return w;
}

void ExerciseWork::setText(std::string text) {
  if (text != m_text) {
    m_text = std::move(text);
    m_unkept = true;
  }
}

std::optional<std::string> ExerciseWork::replaceKeepingBeside(std::string text, const char* suffix,
                                                              const char* notKept) {
  if (text == m_text) {
    return std::nullopt;
  }
  m_keptBeside.clear();
  if (!m_file.empty() && !isStub()) {
    // A name of its own each time: a second reset or load must not replace
    // the text the first one kept (the student's oldest work).
    const std::string base =
        fs::path(m_file).replace_extension().string() + std::string(suffix, std::strlen(suffix) - 5);
    fs::path before = base + ".glsl";
    std::error_code ec;
    for (int n = 2; fs::exists(before, ec) && n <= 1000; ++n) {
      before = base + "-" + std::to_string(n) + ".glsl";
    }
    if (auto problem = writeIntoFolder(before, m_text)) {
      return formatted(notKept, problem->c_str());
    }
    m_keptBeside = before;
  }
  m_text = std::move(text);
  m_unkept = true;
  return std::nullopt;
}

std::optional<std::string> ExerciseWork::resetToStub() {
  return replaceKeepingBeside(m_stub, ".before-reset.glsl", tr("Not reset: your text could not be kept first: %s"));
}

std::optional<std::string> ExerciseWork::load(std::string text) {
  return replaceKeepingBeside(std::move(text), ".before-load.glsl",
                              tr("Not loaded: your text could not be kept first: %s"));
}

std::optional<std::string> ExerciseWork::keep() {
  if (!m_unkept || m_file.empty()) {
    return std::nullopt;
  }
  if (m_readOnly) {
    return formatted(tr("Your work is not kept: %s could not be read when the exercise opened, and is left alone"),
                     m_file.c_str());
  }
  if (auto problem = writeIntoFolder(m_file, m_text)) {
    return problem;
  }
  m_unkept = false;
  return std::nullopt;
}

std::string exerciseWorkKey(std::string_view id, std::string_view origin) {
  bool plain = !id.empty() && id.front() != '.';
  std::string safe;
  for (const char c : id) {
    plain = plain && plainNameCharacter(c);
    safe += plainNameCharacter(c) ? c : '_';
  }
  if (plain && origin.empty()) {
    return std::string(id);
  }
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a(origin.empty() ? id : origin)));
  if (safe.empty() || safe.front() == '.') {
    safe.insert(0, "exercise");
  }
  return safe.substr(0, 64) + "-" + hash;
}

}  // namespace lightlab
