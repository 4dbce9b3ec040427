#include "viewer/undo_history.hpp"

namespace lightlab {

void UndoHistory::push(const EditSnapshot& before, const EditSnapshot& after) {
  if (before == after) {
    return;
  }
  m_undo.push_back(Step{before, after});
  while (m_undo.size() > m_maxSteps) {
    m_undo.pop_front();
  }
  m_redo.clear();
}

void UndoHistory::observe(const EditSnapshot& before, const EditSnapshot& after, bool editInProgress) {
  const bool changed = before != after;
  if (editInProgress) {
    if (changed && !m_editStart) {
      m_editStart = before;  // nothing changed between activation and the first change
    }
    return;
  }
  if (m_editStart) {
    const EditSnapshot start = std::move(*m_editStart);
    m_editStart.reset();
    push(start, after);
  } else if (changed) {
    push(before, after);
  }
}

EditSnapshot UndoHistory::restore(const EditSnapshot& target, const Step& step, const EditSnapshot& current) {
  EditSnapshot out = target;
  if (step.before.scene.camera == step.after.scene.camera) {
    out.scene.camera = current.scene.camera;
  }
  return out;
}

std::optional<EditSnapshot> UndoHistory::undo(const EditSnapshot& current) {
  if (m_editStart) {
    const EditSnapshot start = std::move(*m_editStart);
    m_editStart.reset();
    push(start, current);
  }
  if (m_undo.empty()) {
    return std::nullopt;
  }
  Step step = std::move(m_undo.back());
  m_undo.pop_back();
  EditSnapshot out = restore(step.before, step, current);
  m_redo.push_back(std::move(step));
  return out;
}

std::optional<EditSnapshot> UndoHistory::redo(const EditSnapshot& current) {
  if (m_redo.empty()) {
    return std::nullopt;
  }
  Step step = std::move(m_redo.back());
  m_redo.pop_back();
  EditSnapshot out = restore(step.after, step, current);
  m_undo.push_back(std::move(step));
  return out;
}

void UndoHistory::clear() {
  m_undo.clear();
  m_redo.clear();
  m_editStart.reset();
}

}  // namespace lightlab
