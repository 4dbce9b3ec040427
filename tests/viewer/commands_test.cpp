#include "ui/commands.hpp"

#include <gtest/gtest.h>

#include <set>

namespace lightlab {
namespace {

KeyEvent press(Key key, bool ctrl = false, bool shift = false) {
  KeyEvent e;
  e.key = key;
  e.mods.ctrl = ctrl;
  e.mods.shift = shift;
  return e;
}

constexpr KeyboardFocus kView{};
constexpr KeyboardFocus kLesson{.inLesson = true};
constexpr KeyboardFocus kTypingInLesson{.typing = true, .inLesson = true};

TEST(Commands, AClickersKeysStepThroughALessonOnlyWhileOneIsOpen) {
  for (Key k : {Key::PageDown, Key::Right, Key::Space}) {
    EXPECT_EQ(commandForKey(press(k), kLesson), Command::NextStep) << keyName(k);
  }
  for (Key k : {Key::PageDown, Key::Space}) {
    EXPECT_EQ(commandForKey(press(k), kView), std::nullopt) << keyName(k);
  }
  for (Key k : {Key::PageUp, Key::Left, Key::Backspace}) {
    EXPECT_EQ(commandForKey(press(k), kLesson), Command::PreviousStep) << keyName(k);
  }
  EXPECT_EQ(commandForKey(press(Key::End), kLesson), Command::LastStep);
  EXPECT_EQ(commandForKey(press(Key::N), kLesson), Command::ToggleNotes);
}

TEST(Commands, TheArrowKeysMoveTheSelectedLightAndWithCtrlOrbit) {
  EXPECT_EQ(commandForKey(press(Key::Left), kView), Command::LightLeft);
  EXPECT_EQ(commandForKey(press(Key::Right), kView), Command::LightRight);
  EXPECT_EQ(commandForKey(press(Key::Up), kView), Command::LightUp);
  EXPECT_EQ(commandForKey(press(Key::Down), kView), Command::LightDown);
  EXPECT_EQ(commandForKey(press(Key::Up, false, true), kView), Command::LightNearer);
  EXPECT_EQ(commandForKey(press(Key::Down, false, true), kView), Command::LightFarther);
  EXPECT_EQ(commandForKey(press(Key::Left, true), kView), Command::OrbitLeft);
  EXPECT_EQ(commandForKey(press(Key::Down, true), kView), Command::OrbitDown);
  EXPECT_EQ(commandForKey(press(Key::L), kView), Command::SelectNextLight);
  // + is Shift+= on most layouts: both zoom in.
  EXPECT_EQ(commandForKey(press(Key::Plus), kView), Command::ZoomIn);
  EXPECT_EQ(commandForKey(press(Key::Plus, false, true), kView), Command::ZoomIn);
  EXPECT_EQ(commandForKey(press(Key::Minus), kView), Command::ZoomOut);
  // In a lesson, ← and → are the clicker's; ↑ and ↓ still move the light.
  EXPECT_EQ(commandForKey(press(Key::Right), kLesson), Command::NextStep);
  EXPECT_EQ(commandForKey(press(Key::Up), kLesson), Command::LightUp);
  KeyEvent held = press(Key::Left);
  held.repeat = true;
  EXPECT_EQ(commandForKey(held, kView), Command::LightLeft) << "a held arrow keeps moving the light";
  EXPECT_TRUE(editsScene(Command::LightLeft));
  EXPECT_FALSE(editsScene(Command::OrbitLeft)) << "camera moves are not undo steps, as with the mouse";
}

TEST(Commands, WithThePanelsHoldingTheKeyboardTheArrowsAndSpaceAreTheirs) {
  constexpr KeyboardFocus panels{.panels = true};
  for (Key k : {Key::Left, Key::Right, Key::Up, Key::Down, Key::Space, Key::Backspace}) {
    EXPECT_EQ(commandForKey(press(k), panels), std::nullopt) << keyName(k);
  }
  // In a lesson the clicker's keys still step it after a slider was touched.
  constexpr KeyboardFocus panelsInLesson{.inLesson = true, .panels = true};
  EXPECT_EQ(commandForKey(press(Key::Right), panelsInLesson), Command::NextStep);
  EXPECT_EQ(commandForKey(press(Key::PageDown), panelsInLesson), Command::NextStep);
  EXPECT_EQ(commandForKey(press(Key::Up), panelsInLesson), std::nullopt);
  // F6 gives the keyboard back to the view; Ctrl+arrows orbit from anywhere.
  EXPECT_EQ(commandForKey(press(Key::F6), panels), Command::KeyboardToPanels);
  EXPECT_EQ(commandForKey(press(Key::Left, true), panels), Command::OrbitLeft);
}

TEST(Commands, HomeIsTheFirstStepInALessonAndResetsTheCameraOtherwise) {
  EXPECT_EQ(commandForKey(press(Key::Home), kLesson), Command::FirstStep);
  EXPECT_EQ(commandForKey(press(Key::Home), kView), Command::ResetCamera);
}

TEST(Commands, TypingKeepsTheLessonsKeys) {
  // Space and Backspace belong to a text field being typed in (a step's notes).
  EXPECT_EQ(commandForKey(press(Key::Space), kTypingInLesson), std::nullopt);
  EXPECT_EQ(commandForKey(press(Key::Backspace), kTypingInLesson), std::nullopt);
  EXPECT_EQ(commandForKey(press(Key::Left), KeyboardFocus{.typing = true}), std::nullopt)
      << "the arrows move the text cursor";
}

TEST(Commands, HeldClickerKeysRepeatButJumpsDoNot) {
  KeyEvent held = press(Key::PageDown);
  held.repeat = true;
  EXPECT_EQ(commandForKey(held, kLesson), Command::NextStep);
  held.key = Key::End;
  EXPECT_EQ(commandForKey(held, kLesson), std::nullopt);
}

TEST(Commands, NoKeyMeansTwoCommandsInTheSameState) {
  for (const bool inLesson : {false, true}) {
    std::set<std::tuple<Key, bool, bool>> seen;
    for (const CommandInfo& c : commandTable()) {
      if (c.lessonOnly && !inLesson) {
        continue;
      }
      for (const CommandKey& k : c.keys) {
        if (k.key == Key::Unknown) {
          continue;
        }
        const bool shadowed = !c.lessonOnly && inLesson && [&] {
          for (const CommandInfo& l : commandTable()) {
            for (const CommandKey& lk : l.keys) {
              if (l.lessonOnly && lk.key == k.key && lk.ctrl == k.ctrl && lk.shift == k.shift) {
                return true;
              }
            }
          }
          return false;
        }();
        if (shadowed) {
          continue;  // Home: the lesson's in a lesson, by design
        }
        EXPECT_TRUE(seen.insert({k.key, k.ctrl, k.shift}).second)
            << keyName(k.key) << " is bound twice (" << c.menuLabel << ")";
      }
    }
  }
}

}  // namespace
}  // namespace lightlab
