// The rule that picks the detail large meshes are drawn at (issue 13),
// tested with the caller's clock as plain numbers: no timing in the test.
#include "viewer/detail_choice.hpp"

#include <gtest/gtest.h>

namespace lightlab {
namespace {

using Purpose = DetailChoice::Purpose;

TEST(DetailChoice, AViewAtRestIsFull) {
  DetailChoice choice;
  choice.observe(false, 10.0);
  EXPECT_EQ(choice.detailFor(Purpose::View, 10.0), MeshDetail::Full);
  EXPECT_LT(choice.secondsToFullDetail(10.0), 0.0);
}

TEST(DetailChoice, ADragDrawsTheSimplifiedCopy) {
  DetailChoice choice;
  choice.observe(true, 10.0);
  EXPECT_EQ(choice.detailFor(Purpose::View, 10.0), MeshDetail::Simplified);
  // A long drag stays simplified however long the frames take.
  choice.observe(true, 25.0);
  EXPECT_EQ(choice.detailFor(Purpose::View, 25.0), MeshDetail::Simplified);
}

TEST(DetailChoice, TheFullMeshIsBackWithinHalfASecondOfTheDragsEnd) {
  DetailChoice choice;
  choice.observe(true, 10.0);
  choice.viewDrawn(true);
  choice.observe(false, 10.05);  // released
  EXPECT_EQ(choice.detailFor(Purpose::View, 10.05), MeshDetail::Simplified);
  // The loop is told when to wake for the full frame, and that is soon enough.
  const double wait = choice.secondsToFullDetail(10.05);
  ASSERT_GE(wait, 0.0);
  EXPECT_LE(10.05 + wait, 10.0 + 0.5);
  EXPECT_EQ(choice.detailFor(Purpose::View, 10.05 + wait), MeshDetail::Full);
  EXPECT_TRUE(choice.fullDetailDue(10.05 + wait));
  EXPECT_EQ(choice.detailFor(Purpose::View, 10.5), MeshDetail::Full);
  // Once the full frame is drawn nothing more is due.
  choice.viewDrawn(false);
  EXPECT_LT(choice.secondsToFullDetail(10.6), 0.0);
  EXPECT_FALSE(choice.fullDetailDue(10.6));
}

TEST(DetailChoice, ScreenshotsAreFullEvenDuringADrag) {
  DetailChoice choice;
  choice.observe(true, 10.0);
  EXPECT_EQ(choice.detailFor(Purpose::Screenshot, 10.0), MeshDetail::Full);
  EXPECT_EQ(choice.detailFor(Purpose::Screenshot, 10.1), MeshDetail::Full);
}

TEST(DetailChoice, NoWakeUpWhenNoCopyWasShown) {
  // A drag over a scene without large meshes drew full frames: nothing to redraw after it.
  DetailChoice choice;
  choice.observe(true, 10.0);
  choice.viewDrawn(false);
  choice.observe(false, 10.1);
  EXPECT_LT(choice.secondsToFullDetail(10.1), 0.0);
}

TEST(DetailChoice, TheNoteSaysHowMuchIsDrawn) {
  EXPECT_EQ(simplifiedNoteText({79'996, 1'000'000}), "simplified while moving: 80 k of 1 M triangles");
  EXPECT_EQ(simplifiedNoteText({79'996, 998'000}), "simplified while moving: 80 k of 998 k triangles");
  EXPECT_EQ(simplifiedNoteText({120'000, 2'460'000}), "simplified while moving: 120 k of 2.5 M triangles");
  EXPECT_EQ(simplifiedNoteText({900, 250'000}), "simplified while moving: 900 of 250 k triangles");
}

}  // namespace
}  // namespace lightlab
