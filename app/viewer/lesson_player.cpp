#include "viewer/lesson_player.hpp"

#include "io/atomic_file.hpp"
#include "scene_input.hpp"

#include "lightlab/translation.hpp"

#include <algorithm>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kBuiltin = "builtin:";

}  // namespace

std::optional<LessonParseResult> LessonPlayer::read(const std::string& input) {
  return loadLessonInput(input);
}

void LessonPlayer::open(Lesson lesson, fs::path file) {
  m_lesson = std::move(lesson);
  m_file = std::move(file);
  m_current = 0;
  m_edited = false;
}

fs::path LessonPlayer::folder() const {
  std::error_code ec;
  return m_file.empty() ? fs::current_path(ec) : fs::absolute(m_file, ec).parent_path();
}

std::optional<std::size_t> LessonPlayer::stepFor(Command command) const {
  if (!m_lesson) {
    return std::nullopt;
  }
  const std::size_t last = m_lesson->steps.size() - 1;
  switch (command) {
    case Command::NextStep: return m_current < last ? std::optional(m_current + 1) : std::nullopt;
    case Command::PreviousStep: return m_current > 0 ? std::optional(m_current - 1) : std::nullopt;
    case Command::FirstStep: return std::size_t{0};
    case Command::LastStep: return last;
    default: return std::nullopt;
  }
}

void LessonPlayer::setCurrent(std::size_t index) {
  if (m_lesson) {
    m_current = std::min(index, m_lesson->steps.size() - 1);
  }
}

void LessonPlayer::insertAfterCurrent(LessonStep step) {
  if (!m_lesson) {
    return;
  }
  m_lesson->steps.insert(m_lesson->steps.begin() + static_cast<std::ptrdiff_t>(m_current + 1), std::move(step));
  ++m_current;
  m_edited = true;
}

void LessonPlayer::updateCurrent(const LessonStep& step) {
  if (!m_lesson) {
    return;
  }
  LessonStep& s = m_lesson->steps[m_current];
  s.sceneRef = step.sceneRef;
  s.set = step.set;
  s.scene = step.scene;
  s.tools = step.tools;
  m_edited = true;
}

void LessonPlayer::setCurrentText(std::string title, std::string notes) {
  if (!m_lesson) {
    return;
  }
  LessonStep& s = m_lesson->steps[m_current];
  if (s.title != title || s.notes != notes) {
    s.title = std::move(title);
    s.notes = std::move(notes);
    m_edited = true;
  }
}

void LessonPlayer::moveCurrent(int by) {
  if (!m_lesson) {
    return;
  }
  const auto to = static_cast<long long>(m_current) + by;
  if (to < 0 || to >= static_cast<long long>(m_lesson->steps.size())) {
    return;
  }
  std::swap(m_lesson->steps[m_current], m_lesson->steps[static_cast<std::size_t>(to)]);
  m_current = static_cast<std::size_t>(to);
  m_edited = true;
}

void LessonPlayer::deleteCurrent() {
  if (!m_lesson || m_lesson->steps.size() < 2) {
    return;
  }
  m_lesson->steps.erase(m_lesson->steps.begin() + static_cast<std::ptrdiff_t>(m_current));
  m_current = std::min(m_current, m_lesson->steps.size() - 1);
  m_edited = true;
}

std::optional<std::string> LessonPlayer::saveAs(const fs::path& path) {
  if (!m_lesson) {
    return std::string(i18n::tr("no lesson is open"));
  }
  Lesson saved = *m_lesson;
  std::error_code ec;
  const fs::path from = folder();
  const fs::path to = fs::absolute(path, ec).parent_path();
  for (LessonStep& s : saved.steps) {
    if (!s.sceneRef.empty() && !s.sceneRef.starts_with(kBuiltin)) {
      // The same scene file, named from the folder the lesson goes to.
      const fs::path file =
          (fs::path(s.sceneRef).is_absolute() ? fs::path(s.sceneRef) : from / s.sceneRef).lexically_normal();
      const fs::path relative = file.lexically_relative(to);
      s.sceneRef = (relative.empty() ? file : relative).generic_string();
    }
  }
  const std::string text = lessonToJson(saved);
  if (auto problem = writeFileAtomically(path, [&](std::FILE* out) -> std::optional<std::string> {
        if (std::fwrite(text.data(), 1, text.size(), out) != text.size()) {
          return std::string(i18n::tr("cannot write"));
        }
        return std::nullopt;
      })) {
    return problem;
  }
  *m_lesson = std::move(saved);
  m_file = path;
  m_edited = false;
  return std::nullopt;
}

}  // namespace lightlab
