// A grade report read for the viewer: the one reading of either grading's
// report (the desktop's process, the page's own context).
#include "viewer/exercise_grading.hpp"

#include "lightlab/formatted.hpp"
#include "lightlab/text_translations.hpp"
#include "lightlab/translation.hpp"

#include <cstdio>

namespace lightlab {

namespace {

std::string percent(double share) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", share * 100.0);
  return text;
}

}  // namespace

const char* worded(Wording wording, const char* english) {
  return wording == Wording::English ? english : i18n::tr(english);
}

std::string caseDetail(const ExerciseCaseMeasure& m, Wording wording) {
  if (m.passed) {
    return formatted(worded(wording, i18n::trNoop("%s of %zu pixels within 3/255 of the reference")),
                     percent(m.shareWithin).c_str(), m.pixels);
  }
  // The hint in the reader's language (the exercise file's own translation, or the catalogs').
  const std::string hint = wording == Wording::English ? m.hint : shownText(m.hint);
  // TRANSLATORS: the exercise's hint, then how far off the case is (3/255: the tolerance).
  return formatted(worded(wording, i18n::trNoop("%s (%s within 3/255, worst %d/255)")), hint.c_str(),
                   percent(m.shareWithin).c_str(), m.worst);
}

ExerciseGradeResult exerciseGradeResult(const GradeReport& report) {
  ExerciseGradeResult r;
  switch (report.outcome) {
    case GradeOutcome::Passed: r.kind = ExerciseGradeResult::Kind::Passed; break;
    case GradeOutcome::Failed: r.kind = ExerciseGradeResult::Kind::Failed; break;
    case GradeOutcome::Refused: r.kind = ExerciseGradeResult::Kind::Refused; break;
    case GradeOutcome::CompileError: r.kind = ExerciseGradeResult::Kind::CompileError; break;
    case GradeOutcome::TimedOut: r.kind = ExerciseGradeResult::Kind::TimedOut; break;
    case GradeOutcome::Error: r.kind = ExerciseGradeResult::Kind::Error; break;
  }
  for (const StudentCodeProblem& p : report.problems) {
    r.errors.push_back(ExerciseLineError{p.line, p.message});
  }
  if (r.hasLineErrors() && r.errors.empty()) {
    // Errors outside the student's lines only (or none the log could place).
    r.errors.push_back(ExerciseLineError{0, report.compileLog.empty() ? report.message : report.compileLog});
  }
  for (const CaseResult& c : report.cases) {
    const ExerciseCaseMeasure measure{c.passed, c.pixels, c.shareWithin, c.worst, c.hint};
    ExerciseCaseLine line;
    line.name = c.name;
    line.passed = c.passed;
    line.detail = caseDetail(measure, Wording::English);  // the desktop's worker thread: worded again on the UI's
    r.cases.push_back(std::move(line));
    r.measures.push_back(measure);
  }
  r.firstFailing = report.firstFailing();
  r.message = report.message;
  return r;
}

}  // namespace lightlab
