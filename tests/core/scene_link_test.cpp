#include "lightlab/scene_link.hpp"

#include "lightlab/builtin_scenes.hpp"
#include "lightlab/scene_json.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

TEST(Base64Url, MatchesRfc4648TestVectorsWithoutPadding) {
  // RFC 4648 §10, padding dropped as base64url links do.
  EXPECT_EQ(encodeBase64Url(""), "");
  EXPECT_EQ(encodeBase64Url("f"), "Zg");
  EXPECT_EQ(encodeBase64Url("fo"), "Zm8");
  EXPECT_EQ(encodeBase64Url("foo"), "Zm9v");
  EXPECT_EQ(encodeBase64Url("foob"), "Zm9vYg");
  EXPECT_EQ(encodeBase64Url("fooba"), "Zm9vYmE");
  EXPECT_EQ(encodeBase64Url("foobar"), "Zm9vYmFy");
}

TEST(Base64Url, UsesTheUrlSafeAlphabet) {
  // 0xFB 0xFF encodes to "+/8" in plain base64.
  EXPECT_EQ(encodeBase64Url("\xFB\xFF"), "-_8");
  EXPECT_EQ(decodeBase64Url("-_8", nullptr), std::string("\xFB\xFF"));
  EXPECT_EQ(decodeBase64Url("+/8=", nullptr), std::string("\xFB\xFF"));
}

TEST(Base64Url, DecodesWithAndWithoutPadding) {
  EXPECT_EQ(decodeBase64Url("Zm9vYg", nullptr), "foob");
  EXPECT_EQ(decodeBase64Url("Zm9vYg==", nullptr), "foob");
  EXPECT_EQ(decodeBase64Url("Zm9vYmE=", nullptr), "fooba");
}

TEST(Base64Url, RoundTripsEveryByte) {
  std::string all;
  for (int i = 0; i < 256; ++i) {
    all += static_cast<char>(i);
  }
  for (std::size_t n = 0; n <= all.size(); n += 37) {
    const std::string part = all.substr(0, n);
    EXPECT_EQ(decodeBase64Url(encodeBase64Url(part), nullptr), part) << n;
  }
}

TEST(Base64Url, RejectsForeignCharactersNamingThem) {
  std::string error;
  EXPECT_FALSE(decodeBase64Url("Zm9v!g", &error));
  EXPECT_NE(error.find("character 5 ('!')"), std::string::npos) << error;
  EXPECT_FALSE(decodeBase64Url("Zm9vY", &error));
  EXPECT_NE(error.find("cut short"), std::string::npos) << error;
}

TEST(SceneLink, CarriesTheSceneExactly) {
  const std::string json = sceneToJson(defaultScene());
  const std::string fragment = sceneLinkFragment(json);
  EXPECT_EQ(fragment.rfind("scene=", 0), 0u);
  EXPECT_EQ(fragment.substr(6).find_first_of("+/=#&%"), std::string::npos) << "must need no escaping in a URL";
  EXPECT_EQ(sceneJsonFromLinkFragment("#" + fragment, nullptr), json);
  const SceneParseResult parsed = parseScene(*sceneJsonFromLinkFragment(fragment, nullptr), "link");
  ASSERT_TRUE(parsed.ok()) << parsed.describe();
  EXPECT_EQ(*parsed.scene, defaultScene());
}

TEST(SceneLink, CompactJsonRoundTripsAndIsShorter) {
  for (const BuiltinScene& b : builtinScenes()) {
    const std::string compact = sceneToJson(b.scene, JsonLayout::Compact);
    EXPECT_EQ(compact.find_first_of("\n "), std::string::npos) << b.id;
    EXPECT_LT(compact.size() * 3, sceneToJson(b.scene).size() * 2) << b.id << ": a link should be a third shorter";
    const SceneParseResult parsed = parseScene(compact, "link");
    ASSERT_TRUE(parsed.ok()) << parsed.describe();
    EXPECT_EQ(*parsed.scene, b.scene) << b.id;
  }
}

TEST(SceneLink, FindsTheSceneAmongOtherParameters) {
  EXPECT_EQ(sceneJsonFromLinkFragment("#a=1&scene=Zm9v&b=2", nullptr), "foo");
}

TEST(SceneLink, NoSceneParameterIsNotAnError) {
  std::string error = "untouched";
  EXPECT_FALSE(sceneJsonFromLinkFragment("#other=1", &error));
  EXPECT_TRUE(error.empty());
  EXPECT_FALSE(sceneJsonFromLinkFragment("", &error));
  EXPECT_FALSE(sceneJsonFromLinkFragment("#scenery=Zm9v", &error));
}

TEST(SceneLink, BrokenSceneParameterSaysWhy) {
  std::string error;
  EXPECT_FALSE(sceneJsonFromLinkFragment("#scene=%%%", &error));
  EXPECT_NE(error.find("not readable"), std::string::npos) << error;
}

}  // namespace
}  // namespace lightlab
