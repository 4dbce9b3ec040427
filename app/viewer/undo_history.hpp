#pragma once

#include "lightlab/scene.hpp"

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

namespace lightlab {

/// What one undo step restores: the scene and the panels' memory of the
/// Phong α behind a matched Blinn-Phong exponent (UiState), which must move
/// with the scene's shininess.
struct EditSnapshot {
  Scene scene;
  bool matchHighlight = false;
  std::vector<float> phongShininess;
  friend bool operator==(const EditSnapshot&, const EditSnapshot&) = default;
};

/// Undo and redo of the edits made with the panels (every slider, button,
/// colour and checkbox) and by dragging a light's marker.
///
/// The viewer calls observe() once per frame with the state before and after
/// that frame's edits and whether an edit is still in progress (an ImGui item
/// is active, or a marker is being dragged). A drag is one step: the state
/// when it began is kept until it ends, and one step is pushed then if the
/// state differs. A one-frame edit (a click on a button) is a step by itself.
///
/// Camera moves with the mouse are not steps (the viewer passes states whose
/// cameras agree). A step whose camera did not change leaves the current
/// camera alone when it is undone or redone, so undoing a slider never
/// throws away an orbit made since.
class UndoHistory {
 public:
  explicit UndoHistory(std::size_t maxSteps = 200) : m_maxSteps(maxSteps) {}

  void observe(const EditSnapshot& before, const EditSnapshot& after, bool editInProgress);
  /// Records one finished edit (a scripted `set`, say) as a step of its own.
  void push(const EditSnapshot& before, const EditSnapshot& after);

  /// The state to go to from `current`; nullopt when there is nothing to undo
  /// (redo). An edit still in progress is finished first.
  std::optional<EditSnapshot> undo(const EditSnapshot& current);
  std::optional<EditSnapshot> redo(const EditSnapshot& current);

  bool canUndo() const { return !m_undo.empty() || m_editStart.has_value(); }
  bool canRedo() const { return !m_redo.empty(); }
  /// Forgets everything (a new scene was opened).
  void clear();

 private:
  struct Step {
    EditSnapshot before;
    EditSnapshot after;
  };
  static EditSnapshot restore(const EditSnapshot& target, const Step& step, const EditSnapshot& current);
  std::size_t m_maxSteps;
  std::deque<Step> m_undo;
  std::vector<Step> m_redo;
  std::optional<EditSnapshot> m_editStart;
};

}  // namespace lightlab
