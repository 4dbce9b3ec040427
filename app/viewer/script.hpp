#pragma once

#include <filesystem>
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
///
/// A command waits until screenshots still being written are on disk.
struct ScriptCommand {
  enum class Kind { Key, Set, Open, Drop, Frames, Sleep, Quit, Teach };
  Kind kind = Kind::Frames;
  std::string argument;
  int line = 0;
};

/// Reads and checks a script; nullopt with `error` naming the line at the
/// first bad command.
std::optional<std::vector<ScriptCommand>> loadScript(const std::filesystem::path& path, std::string* error);

}  // namespace lightlab
