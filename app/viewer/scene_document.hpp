#pragma once

#include "lightlab/scene.hpp"
#include "viewer/undo_history.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace lightlab {

class ConfigStore;

/// The scene being edited, as a document: where it came from (relative glTF
/// paths resolve against its folder), the scene as it was opened (Reset
/// camera returns there), its undo history, and whether it changed since it
/// was last kept for the next start (autosave).
class SceneDocument {
 public:
  /// The last change is kept this long after it was made (and on exit).
  static constexpr double kAutosaveDelaySeconds = 2.0;

  /// What the panels edit and the view draws.
  Scene scene;

  /// A scene read from a file, a LightLab PNG or builtin:ID.
  struct Opened {
    Scene scene;
    std::filesystem::path base;  ///< its folder (the current folder for built-ins)
    std::string name;            ///< for the title: the file's name, or the built-in's title
    bool builtin = false;
  };
  /// Reads `input`; nullopt with `error` listing every problem.
  static std::optional<Opened> read(const std::string& input, std::string* error);
  /// builtin:ID without the prefix; nullopt for an unknown id.
  static std::optional<Opened> builtin(std::string_view id);

  /// Makes `s` the document (an open is not an undo step: the history
  /// starts again). glTF paths are made absolute in memory, so saving
  /// elsewhere keeps naming the same files.
  void replace(const Scene& s, const std::filesystem::path& base, double now);
  /// Writes the scene as JSON at `path`, glTF paths relative to its folder.
  /// An error message naming the file, or nullopt.
  std::optional<std::string> saveAs(const std::filesystem::path& path) const;

  const Scene& asOpened() const { return m_opened; }
  const std::filesystem::path& base() const { return m_base; }
  /// Counts replace(): an edit observed across a replace is no undo step.
  int generation() const { return m_generation; }
  UndoHistory& history() { return m_history; }
  const UndoHistory& history() const { return m_history; }

  /// The scene changed at `now` (it will be kept after the delay).
  void changed(double now) { m_changedAt = now; }
  /// Forgets that there is anything to keep (a scene just opened at start).
  void kept() { m_changedAt = -1.0; }
  /// Seconds until a change is due to be kept; negative when nothing is.
  double secondsToAutosave(double now) const;
  /// Keeps the scene in `config` when a change is due (or any change, or
  /// none, when `force`: on exit the scene is always kept). True when it
  /// wrote; `error` set when that failed.
  bool autosave(const ConfigStore& config, double now, bool force, std::string* error);

 private:
  Scene m_opened;
  std::filesystem::path m_base;
  UndoHistory m_history;
  int m_generation = 0;
  double m_changedAt = -1.0;  // time of the last change not yet kept
};

}  // namespace lightlab
