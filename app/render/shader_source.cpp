#include "render/shader_source.hpp"

#include "render/embedded_files.hpp"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

namespace lightlab {

ShaderFileSource ShaderFileSource::fromEnvironment() {
  if (const char* dir = std::getenv("LIGHTLAB_SHADER_DIR"); dir && *dir) {
    return ShaderFileSource(std::filesystem::path(dir));
  }
#ifdef LIGHTLAB_SOURCE_SHADER_DIR
  return ShaderFileSource(std::filesystem::path(LIGHTLAB_SOURCE_SHADER_DIR));
#else
  return ShaderFileSource();
#endif
}

ShaderFileSource ShaderFileSource::withFile(std::string name, std::string text) const {
  ShaderFileSource copy = *this;
  copy.m_files.insert_or_assign(std::move(name), std::move(text));
  return copy;
}

ShaderFileSource ShaderFileSource::withDefine(std::string define) const {
  ShaderFileSource copy = *this;
  copy.m_defines.push_back(std::move(define));
  return copy;
}

std::optional<std::string> ShaderFileSource::read(std::string_view name) const {
  if (const auto it = m_files.find(name); it != m_files.end()) {
    return it->second;
  }
  if (m_folder) {
    std::ifstream in(*m_folder / std::string(name), std::ios::binary);
    if (in) {
      std::ostringstream text;
      text << in.rdbuf();
      return text.str();
    }
  }
  for (const EmbeddedFile& f : embeddedShaderFiles()) {
    if (f.name == name) {
      return std::string(f.contents);
    }
  }
  return std::nullopt;
}

namespace {

constexpr int kMaxIncludeDepth = 8;

bool appendFile(const ShaderFileSource& source, const std::string& name, int depth, AssembledStage& out,
                std::string* error) {
  const std::optional<std::string> text = source.read(name);
  if (!text) {
    *error = "shader file '" + name + "' not found";
    return false;
  }
  const auto index = out.fileNames.size();
  out.fileNames.push_back(name);
  out.text += "#line 1 " + std::to_string(index) + "\n";
  std::istringstream lines(*text);
  std::string line;
  int lineNumber = 0;
  static const std::regex includeLine(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
  static const std::regex conditionalLine(R"(^\s*#\s*(endif|else|elif)\b.*$)");
  while (std::getline(lines, line)) {
    ++lineNumber;
    std::smatch m;
    if (std::regex_match(line, m, includeLine)) {
      if (depth >= kMaxIncludeDepth) {
        *error = name + ":" + std::to_string(lineNumber) + ": includes nest deeper than " +
                 std::to_string(kMaxIncludeDepth) + " (a cycle?)";
        return false;
      }
      std::string nested;
      if (!appendFile(source, m[1].str(), depth + 1, out, &nested)) {
        *error = name + ":" + std::to_string(lineNumber) + ": " + nested;
        return false;
      }
      out.text += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(index) + "\n";
      continue;
    }
    out.text += line;
    out.text += '\n';
    // An include inside a group the preprocessor skips (#ifdef FEATURE off)
    // leaves its #line restore skipped too, while the skipped lines still
    // count: restore the numbering again after every conditional.
    if (std::regex_match(line, conditionalLine)) {
      out.text += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(index) + "\n";
    }
  }
  return true;
}

}  // namespace

GlslDialect buildGlslDialect() {
#ifdef __EMSCRIPTEN__
  return GlslDialect::Es300;
#else
  return GlslDialect::Core330;
#endif
}

std::optional<AssembledStage> assembleStage(const ShaderFileSource& source, std::string_view mainFile,
                                            const std::vector<std::string>& defines, std::string* error,
                                            GlslDialect dialect) {
  AssembledStage stage;
  // highp everywhere: the contract's numbers (a highlight at α = 1000) need
  // full float precision, which mediump does not promise.
  stage.text = dialect == GlslDialect::Es300 ? "#version 300 es\nprecision highp float;\nprecision highp int;\n"
                                             : "#version 330 core\n";
  for (const std::string& d : defines) {
    stage.text += "#define " + d + "\n";
  }
  for (const std::string& d : source.extraDefines()) {
    stage.text += "#define " + d + "\n";
  }
  std::string problem;
  if (!appendFile(source, std::string(mainFile), 0, stage, &problem)) {
    if (error) {
      *error = problem;
    }
    return std::nullopt;
  }
  return stage;
}

}  // namespace lightlab
