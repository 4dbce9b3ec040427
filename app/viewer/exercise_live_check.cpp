#include "viewer/exercise_live_check.hpp"

#include <algorithm>
#include <utility>

namespace lightlab {

void ExerciseLiveCheck::reset(double now) {
  *this = ExerciseLiveCheck();
  m_dueAt = now;
}

void ExerciseLiveCheck::edited(double now) {
  m_dueAt = now + kPauseSeconds;
}

void ExerciseLiveCheck::checkNow(double now) {
  m_dueAt = now;
}

bool ExerciseLiveCheck::due(double now) const {
  return !m_running && m_dueAt && now >= *m_dueAt;
}

double ExerciseLiveCheck::secondsToDue(double now) const {
  if (m_running || !m_dueAt) {
    return -1.0;
  }
  return std::max(0.0, *m_dueAt - now);
}

void ExerciseLiveCheck::start(std::string source) {
  m_running = true;
  m_dueAt.reset();
  m_checking = std::move(source);
}

void ExerciseLiveCheck::finish(const ExerciseGradeResult& outcome) {
  if (!m_running) {
    return;
  }
  m_running = false;
  m_last = outcome;
  if (outcome.ran()) {
    m_problem.reset();
    if (m_drawn != m_checking) {
      m_drawn = m_checking;
      m_drawnChanged = true;
    }
  } else {
    m_problem = outcome;
  }
}

ExerciseLiveCheck::Phase ExerciseLiveCheck::phase() const {
  if (m_running) {
    return Phase::Checking;
  }
  return m_dueAt ? Phase::Waiting : Phase::Idle;
}

bool ExerciseLiveCheck::takeDrawnChanged() {
  return std::exchange(m_drawnChanged, false);
}

}  // namespace lightlab
