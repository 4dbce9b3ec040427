// The splice: the student's function in place of the shipped one, in the
// assembled stage, with the shipped file's lines where they were.

#include "render/exercise_program.hpp"

#include "lightlab/exercise.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace lightlab {
namespace {

TEST(ExerciseProgram, EverySeamIsDefinedInItsShippedFileWithItsSignature) {
  const ShaderFileSource shipped;  // the embedded copies, as an installed binary has them
  for (const ExerciseSeam& seam : exerciseSeams()) {
    const auto text = shipped.read(seam.file);
    ASSERT_TRUE(text) << seam.file;
    const auto def = findSeamDefinition(*text, seam);
    ASSERT_TRUE(def) << seam.signature << " is not in " << seam.file;
    EXPECT_EQ(text->substr(def->begin, seam.signature.size()), seam.signature);
    EXPECT_EQ((*text)[def->end - 1], '}');
  }
}

TEST(ExerciseProgram, TheStudentsFunctionReplacesTheShippedOneAndLinesStay) {
  const ShaderFileSource shipped;
  const ExerciseSeam& seam = *findExerciseSeam("specularTerm");
  const std::string code = "float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {\n  return 0.25;\n}\n";
  std::string error;
  const auto source = exerciseShaderSource(shipped, seam, code, "mine.glsl", &error);
  ASSERT_TRUE(source) << error;
  const std::string before = *shipped.read("lighting.glsl");
  const std::string after = *source->read("lighting.glsl");
  EXPECT_EQ(std::count(before.begin(), before.end(), '\n'), std::count(after.begin(), after.end(), '\n'));
  EXPECT_NE(after.find("#define pow(x, y) lightlabDefinedPow(x, y)\n#include \"mine.glsl\"\n#undef pow\n"),
            std::string::npos);
  EXPECT_EQ(after.find("specularPower(max(dot(r, v), 0.0), alpha)"), std::string::npos) << "the shipped body is gone";
  EXPECT_EQ(source->read("mine.glsl"), code);

  const auto stage = assembleStage(*source, "phong.frag", {}, &error);
  ASSERT_TRUE(stage) << error;
  const auto student = std::find(stage->fileNames.begin(), stage->fileNames.end(), "mine.glsl");
  ASSERT_NE(student, stage->fileNames.end());
  const auto index = std::to_string(student - stage->fileNames.begin());
  EXPECT_NE(stage->text.find("#line 1 " + index + "\n" + code), std::string::npos);
  // The shipped text after the function goes on at the line it has in the file.
  const auto lighting = std::to_string(std::find(stage->fileNames.begin(), stage->fileNames.end(), "lighting.glsl") -
                                       stage->fileNames.begin());
  const auto def = findSeamDefinition(before, seam);
  // The definition's first line L holds pow's guard, L+1 its #define, L+2 the include: the text goes on at L+3.
  const auto lineAfter = std::count(before.begin(), before.begin() + static_cast<std::ptrdiff_t>(def->begin), '\n') + 4;
  EXPECT_NE(stage->text.find("#line " + std::to_string(lineAfter) + " " + lighting + "\n"), std::string::npos)
      << stage->text;
}

TEST(ExerciseProgram, TheSeamsDefineReachesEveryStageAndAHashNeverTheAssembler) {
  const ShaderFileSource shipped;
  const ExerciseSeam& seam = *findExerciseSeam("worldNormal");
  std::string error;
  const auto source =
      exerciseShaderSource(shipped, seam, "vec3 worldNormal(mat4 m, vec3 n) { return n; }", "s.glsl", &error);
  ASSERT_TRUE(source) << error;
  const auto stage = assembleStage(*source, "phong.vert", {"A"}, &error);
  ASSERT_TRUE(stage) << error;
  EXPECT_NE(stage->text.find("#define A\n#define LIGHTLAB_EXERCISE_NORMAL_AS_IS\n"), std::string::npos);
  EXPECT_FALSE(exerciseShaderSource(shipped, seam, "#include \"/etc/passwd\"\n", "s.glsl", &error));
  // A student's file named like a shipped one does not replace it.
  const auto renamed =
      exerciseShaderSource(shipped, seam, "vec3 worldNormal(mat4 m, vec3 n) { return n; }", "lighting.glsl", &error);
  ASSERT_TRUE(renamed);
  EXPECT_EQ(renamed->read("lighting.glsl"), shipped.read("lighting.glsl"));
}

}  // namespace
}  // namespace lightlab
