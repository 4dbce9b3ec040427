#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// `lightlab --script FILE`: commands the viewer runs one per frame, after
/// the window is up, as if a user did them. For demonstrations and for the
/// end-to-end test. One command per line; `#` starts a comment.
///
///   key CHORD        press a key as the keyboard would: F12, Ctrl+S, Tab, ...
///   set PATH=VALUE   change the scene as a slider would, with the scene
///                    file's rules: set objects[0].material.shininess=128
///                    (one undo step, as a slider drag is)
///   open FILE        open a scene (.json, LightLab .png, builtin:ID) or a model
///                    (.gltf, .glb), as File ▸ Open does
///   drop FILE        hand FILE to the window's drop callback, exactly as if
///                    it were dropped onto the window (X drag-and-drop cannot
///                    be driven under Xvfb)
///   frames N         draw N frames before the next command
///   sleep SECONDS    wait before the next command
///   quit             close the window (state is saved as on a normal close)
///   teach WHAT VALUE the Teach tools: probe on, split models, divider 0.3,
///                    difference on, terms specular, normal-matrix model, ...
///                    (TeachTools::command lists them)
///   export-animation SPEC FRAMES FPS OUT [WxH]
///                    start File ▸ Export animation…'s job with these choices:
///                    SPEC is KEY=FROM..TO[:log], light:K or camera; OUT's
///                    extension chooses the format (a folder ending in '/':
///                    PNG frames). Later commands wait until it has ended,
///                    except cancel-export
///   cancel-export    the window's Cancel
///   check-layout FILE
///                    write into FILE the text that does not fit in the
///                    next frame (ui/layout_check: a label past its panel's
///                    edge or its button's frame, a character without a
///                    glyph): "controls N" then one problem a line
///
/// A command waits until screenshots still being written are on disk.
struct ScriptCommand {
  enum class Kind { Key, Set, Open, Drop, Frames, Sleep, Quit, Teach, ExportAnimation, CancelExport, CheckLayout };
  Kind kind = Kind::Frames;
  std::string argument;
  int line = 0;
};

/// Reads and checks a script; nullopt with `error` naming the line at the
/// first bad command.
std::optional<std::vector<ScriptCommand>> loadScript(const std::filesystem::path& path, std::string* error);

struct KeyEvent;
class Notices;

/// Carries a loaded script out, one command per frame, through the hands
/// the viewer lends it (the same paths a user's key, drop or slider takes).
class ScriptRunner {
 public:
  /// Each returns an error message, or nullopt when it went well.
  struct Hands {
    std::function<void(const KeyEvent&)> key;
    std::function<std::optional<std::string>(const std::string& assignment)> set;
    std::function<void(const std::string& file)> open;
    std::function<void(const std::string& file)> drop;
    std::function<std::optional<std::string>(const std::string& what)> teach;
    std::function<void()> quit;
    std::function<std::optional<std::string>(const std::string& argument)> exportAnimation;
    std::function<void()> cancelExport;
    std::function<void(const std::string& file)> checkLayout;
  };

  ScriptRunner() = default;
  ScriptRunner(std::vector<ScriptCommand> commands, std::string fileName)
      : m_commands(std::move(commands)), m_fileName(std::move(fileName)) {}

  bool running() const { return m_next < m_commands.size(); }
  /// The next command is `kind` (an export in progress lets only cancel-export through).
  bool nextIs(ScriptCommand::Kind kind) const { return running() && m_commands[m_next].kind == kind; }
  /// Runs the next command if its turn has come (`ready` false holds it:
  /// a screenshot is still being written). True when one ran. Errors are
  /// notices naming FILE:LINE.
  bool step(bool ready, double now, const Hands& hands, Notices& notices);

 private:
  std::vector<ScriptCommand> m_commands;
  std::string m_fileName;
  std::size_t m_next = 0;
  int m_framesLeft = 0;
  double m_sleepUntil = 0.0;
};

}  // namespace lightlab
