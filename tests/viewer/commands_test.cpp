#include "ui/commands.hpp"

#include <gtest/gtest.h>

#include <set>

namespace lightlab {
namespace {

KeyEvent press(Key key) {
  KeyEvent e;
  e.key = key;
  return e;
}

TEST(Commands, AClickersKeysStepThroughALessonOnlyWhileOneIsOpen) {
  for (Key k : {Key::PageDown, Key::Right, Key::Space}) {
    EXPECT_EQ(commandForKey(press(k), false, true), Command::NextStep) << keyName(k);
    EXPECT_EQ(commandForKey(press(k), false, false), std::nullopt) << keyName(k);
  }
  for (Key k : {Key::PageUp, Key::Left, Key::Backspace}) {
    EXPECT_EQ(commandForKey(press(k), false, true), Command::PreviousStep) << keyName(k);
  }
  EXPECT_EQ(commandForKey(press(Key::End), false, true), Command::LastStep);
  EXPECT_EQ(commandForKey(press(Key::N), false, true), Command::ToggleNotes);
}

TEST(Commands, HomeIsTheFirstStepInALessonAndResetsTheCameraOtherwise) {
  EXPECT_EQ(commandForKey(press(Key::Home), false, true), Command::FirstStep);
  EXPECT_EQ(commandForKey(press(Key::Home), false, false), Command::ResetCamera);
}

TEST(Commands, TypingKeepsTheLessonsKeys) {
  // Space and Backspace belong to a text field being typed in (a step's notes).
  EXPECT_EQ(commandForKey(press(Key::Space), true, true), std::nullopt);
  EXPECT_EQ(commandForKey(press(Key::Backspace), true, true), std::nullopt);
}

TEST(Commands, HeldClickerKeysRepeatButJumpsDoNot) {
  KeyEvent held = press(Key::PageDown);
  held.repeat = true;
  EXPECT_EQ(commandForKey(held, false, true), Command::NextStep);
  held.key = Key::End;
  EXPECT_EQ(commandForKey(held, false, true), std::nullopt);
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
