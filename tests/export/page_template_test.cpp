#include "export/page_template.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

TemplateValues values() {
  TemplateValues v;
  v.flags = {{"ON", true}, {"OFF", false}};
  v.text = {{"N", "3"}, {"BLOCK", "line one\nline two"}};
  return v;
}

TEST(PageTemplate, KeepsOnlyTheLinesOfTheFlagsThatAreSet) {
  const ExpandedTemplate e = expandTemplate(
      "t", "a\n@if ON\nb\n@else\nc\n@endif\n@if OFF\nd\n@else\ne\n@endif\n@if !OFF\nf\n@endif\n", values());
  ASSERT_TRUE(e.ok()) << e.error;
  EXPECT_EQ(e.text, "a\nb\ne\nf\n");
}

TEST(PageTemplate, NestedBlocksInsideADroppedOneStayDropped) {
  const ExpandedTemplate e = expandTemplate("t", "@if OFF\n  @if ON\nx\n  @else\ny\n  @endif\n@endif\nz", values());
  ASSERT_TRUE(e.ok()) << e.error;
  EXPECT_EQ(e.text, "z");
}

TEST(PageTemplate, SubstitutesValuesWithoutExpandingThemAgain) {
  TemplateValues v = values();
  v.text["SELF"] = "${N}";
  const ExpandedTemplate e = expandTemplate("t", "u[${N}] ${SELF}\n  ${BLOCK}\n", v);
  ASSERT_TRUE(e.ok()) << e.error;
  EXPECT_EQ(e.text, "u[3] ${N}\n  line one\nline two\n");
}

TEST(PageTemplate, NamesTheLineOfAnUnknownFlagOrValue) {
  EXPECT_EQ(expandTemplate("page.html", "a\n@if TYPO\n@endif\n", values()).error, "page.html:2: no flag named TYPO");
  EXPECT_EQ(expandTemplate("page.html", "a\nb ${TITEL}\n", values()).error, "page.html:2: no value named TITEL");
  EXPECT_EQ(expandTemplate("page.html", "x ${N\n", values()).error, "page.html:1: '${' without its '}'");
}

TEST(PageTemplate, RefusesUnbalancedBlocks) {
  EXPECT_EQ(expandTemplate("t", "@if ON\nx\n", values()).error, "t:2: @if not closed by @endif");
  EXPECT_EQ(expandTemplate("t", "@endif\n", values()).error, "t:1: @endif without its @if");
  EXPECT_EQ(expandTemplate("t", "@else\n", values()).error, "t:1: @else without its @if");
  EXPECT_EQ(expandTemplate("t", "@if ON\n@else\n@else\n@endif\n", values()).error, "t:3: @else without its @if");
  EXPECT_TRUE(expandTemplate("t", "@if ON\n@else\n@else\n@endif\n", values()).text.empty());
}

}  // namespace
}  // namespace lightlab
