#include "render/exercise_program.hpp"

#include <algorithm>
#include <cctype>

namespace lightlab {

namespace {

// One space between words, none around ( ) and ,: "float f( vec3 n,vec3 l )"
// and "float f(vec3 n, vec3 l)" read alike.
std::string collapsedWhitespace(std::string_view text) {
  const auto punct = [](char c) { return c == '(' || c == ')' || c == ','; };
  std::string out;
  bool space = false;
  for (const char c : text) {
    if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      space = true;
      continue;
    }
    if (space && !out.empty() && !punct(c) && !punct(out.back())) {
      out += ' ';
    }
    space = false;
    out += c;
  }
  return out;
}

// pow(|x|, y) for each of pow's types, on one line (see exerciseShaderSource).
constexpr std::string_view kDefinedPow =
    "float lightlabDefinedPow(float x, float y) { return pow(abs(x), y); } "
    "vec2 lightlabDefinedPow(vec2 x, vec2 y) { return pow(abs(x), y); } "
    "vec3 lightlabDefinedPow(vec3 x, vec3 y) { return pow(abs(x), y); } "
    "vec4 lightlabDefinedPow(vec4 x, vec4 y) { return pow(abs(x), y); }";

// A name the assembler can include: no quote or line break, and not the name
// of a shipped file.
std::string includableName(std::string_view wanted) {
  const bool plain = !wanted.empty() && std::none_of(wanted.begin(), wanted.end(), [](char c) {
    return c == '"' || c == '\n' || c == '\r' || std::iscntrl(static_cast<unsigned char>(c)) != 0;
  });
  // Only the shipped names are taken: the student's file is read from the
  // override whatever is on disk under its name.
  if (plain && !ShaderFileSource().read(wanted)) {
    return std::string(wanted);
  }
  return "student.glsl";
}

}  // namespace

std::optional<SeamDefinition> findSeamDefinition(std::string_view text, const ExerciseSeam& seam) {
  const std::string wanted = collapsedWhitespace(seam.signature);
  const std::string name = std::string(seam.name) + "(";
  for (std::size_t at = text.find(name); at != std::string_view::npos; at = text.find(name, at + 1)) {
    const std::size_t lineStart = text.rfind('\n', at) == std::string_view::npos ? 0 : text.rfind('\n', at) + 1;
    const std::size_t brace = text.find('{', at);
    const std::size_t semicolon = text.find(';', at);
    if (brace == std::string_view::npos || semicolon < brace) {
      continue;  // a call or a prototype
    }
    if (collapsedWhitespace(text.substr(lineStart, brace - lineStart)) != wanted) {
      continue;
    }
    int depth = 0;
    for (std::size_t i = brace; i < text.size(); ++i) {
      if (text.substr(i, 2) == "//") {
        i = std::min(text.find('\n', i), text.size());
        continue;
      }
      depth += text[i] == '{' ? 1 : text[i] == '}' ? -1 : 0;
      if (depth == 0) {
        return SeamDefinition{lineStart, i + 1};
      }
    }
    return std::nullopt;
  }
  return std::nullopt;
}

std::optional<ShaderFileSource> exerciseShaderSource(const ShaderFileSource& base, const ExerciseSeam& seam,
                                                     std::string_view studentCode, std::string_view studentFileName,
                                                     std::string* error) {
  if (studentCode.find('#') != std::string_view::npos) {
    // checkStudentCode refuses these with the line; never reach the assembler.
    *error = "the student's code holds a preprocessor line (#): check it with checkStudentCode first";
    return std::nullopt;
  }
  const std::string file(seam.file);
  const std::optional<std::string> shipped = base.read(file);
  if (!shipped) {
    *error = "shader file '" + file + "' not found";
    return std::nullopt;
  }
  const std::optional<SeamDefinition> def = findSeamDefinition(*shipped, seam);
  if (!def) {
    *error = file + " has no definition " + std::string(seam.signature) +
             " (the function an exercise replaces: the shaders must keep its signature)";
    return std::nullopt;
  }
  const std::string name = includableName(studentFileName);
  // The student's code sees pow() as pow(|x|, y). GLSL leaves pow of a
  // negative x undefined and llvmpipe's max(NaN, 0) is 0, so the classic
  // "max(pow(r.v, alpha), 0)" would match the reference here and fail on
  // another GPU; with |x| it shows as a second highlight and fails here too.
  // A correct solution never hands pow a negative x, so it cannot tell.
  // These lines, the include and the #undef take the definition's first
  // lines; blank lines keep the lines after it where they were, so the
  // shipped file's numbers hold.
  const auto lines = std::count(shipped->begin() + static_cast<std::ptrdiff_t>(def->begin),
                                shipped->begin() + static_cast<std::ptrdiff_t>(def->end), '\n');
  std::string spliced = shipped->substr(0, def->begin);
  spliced += std::string(kDefinedPow) + "\n#define pow(x, y) lightlabDefinedPow(x, y)\n";
  spliced += "#include \"" + name + "\"\n#undef pow";
  spliced.append(static_cast<std::size_t>(std::max<std::ptrdiff_t>(lines - 3, 0)), '\n');
  spliced += shipped->substr(def->end);
  ShaderFileSource source = base.withFile(file, std::move(spliced)).withFile(name, std::string(studentCode));
  if (!seam.define.empty()) {
    source = source.withDefine(std::string(seam.define));
  }
  return source;
}

}  // namespace lightlab
