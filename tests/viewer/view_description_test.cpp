// The view's words for a screen reader follow the scene, once a change has
// settled: a drag is one description when it stops, not one a frame.
#include "viewer/view_description.hpp"

#include "lightlab/builtin_scenes.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

TEST(ViewDescription, DescribesTheSceneOnceItHasSettledAndOnlyWhenItsWordsChange) {
  ViewDescription d;
  EXPECT_LT(d.secondsToDue(0.0), 0.0) << "nothing seen yet";
  Scene scene = defaultScene();
  d.observe(scene, 16.0f / 9.0f, 0.0);
  EXPECT_NEAR(d.secondsToDue(0.0), ViewDescription::kSettleSeconds, 1e-9);
  EXPECT_FALSE(d.take(0.1).has_value()) << "not settled";
  const auto first = d.take(1.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_NE(first->find("sphere"), std::string::npos) << *first;
  EXPECT_NE(first->find("Phong"), std::string::npos) << *first;
  EXPECT_LT(d.secondsToDue(1.0), 0.0);

  // A drag: the scene changes every frame; nothing is said until it stops.
  for (int i = 0; i < 10; ++i) {
    scene.objects[0].material.shininess = 32.0f + 20.0f * static_cast<float>(i);
    d.observe(scene, 16.0f / 9.0f, 2.0 + 0.05 * i);
    EXPECT_FALSE(d.take(2.0 + 0.05 * i).has_value());
  }
  const auto settled = d.take(3.5);
  ASSERT_TRUE(settled.has_value());
  EXPECT_NE(settled->find("α 212"), std::string::npos) << *settled;

  // A change that leaves the words as they were says nothing again.
  scene.objects[0].material.shininess = 212.0001f;
  d.observe(scene, 16.0f / 9.0f, 4.0);
  EXPECT_FALSE(d.take(5.0).has_value());
  EXPECT_EQ(d.text(), *settled);
}

TEST(ViewDescriptionTest, WhatTheViewAddsIsSaidAfterTheSceneAndAChangeOfItAloneIsSaidAgain) {
  ViewDescription d;
  const Scene scene = defaultScene();
  d.observe(scene, 1.5f, 0.0);
  const auto plain = d.take(1.0);
  ASSERT_TRUE(plain.has_value());
  d.observe(scene, 1.5f, 2.0, "Split view: Phong on the left, Blinn-Phong on the right");
  const auto split = d.take(3.0);
  ASSERT_TRUE(split.has_value()) << "the split alone changed the words";
  EXPECT_EQ(*split, *plain + ". Split view: Phong on the left, Blinn-Phong on the right");
  d.observe(scene, 1.5f, 4.0);
  EXPECT_EQ(d.take(5.0), plain) << "the split closed: the scene's words again";
}

}  // namespace
}  // namespace lightlab
