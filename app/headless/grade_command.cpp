#include "headless/grade_command.hpp"

#include "lightlab/exercise.hpp"

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace lightlab {

namespace {

std::string percent(double share) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(share < 1.0 && share > 0.999 ? 2 : 1) << share * 100.0 << "%";
  return out.str();
}

void printReport(const GradeReport& report, const Exercise& exercise, const std::string& file) {
  std::cout << exercise.id << ": " << exercise.title << "\n";
  for (const StudentCodeProblem& p : report.problems) {
    std::cout << p.describe(file) << "\n";
  }
  for (std::size_t i = 0; i < report.cases.size(); ++i) {
    const CaseResult& c = report.cases[i];
    std::cout << "case " << i + 1 << " " << (c.passed ? "passed" : "FAILED") << ": " << c.name << " ("
              << percent(c.shareWithin) << " of " << c.pixels << " pixels within 3/255, worst " << c.worst << "/255)\n";
    if (!c.passed) {
      std::cout << "  hint: " << c.hint << "\n";
    }
  }
  // Refused and compile errors were listed above, each at its line.
  const std::string summary = report.outcome == GradeOutcome::Refused ? "nothing was compiled (see above)"
                              : report.outcome == GradeOutcome::CompileError && !report.problems.empty()
                                  ? "does not compile (see above)"
                                  : report.message;
  std::cout << outcomeName(report.outcome) << ": " << summary << "\n";
}

}  // namespace

int runGradeCommand(const GradeCommand& command) {
  const ExerciseParseResult parsed = loadExercise(command.exercise);
  if (!parsed.ok()) {
    std::cerr << "lightlab grade: " << parsed.describe() << "\n";
    return 2;
  }
  std::ifstream in(command.student, std::ios::binary);
  if (!in) {
    std::cerr << "lightlab grade: " << command.student << ": cannot read the student's file\n";
    return 2;
  }
  std::ostringstream code;
  code << in.rdbuf();
  if (!(command.timeLimit > 0.0)) {
    std::cerr << "lightlab grade: --time-limit: expected a number of seconds above 0\n";
    return 2;
  }
  GradeOptions options;
  options.timeLimitSeconds = command.timeLimit;
  options.studentFileName = command.student;
  const GradeReport report = gradeExercise(*parsed.exercise, code.str(), options);
  if (command.json) {
    std::cout << gradeReportToJson(report, *parsed.exercise);
  } else {
    printReport(report, *parsed.exercise, command.student);
  }
  std::cout.flush();
  if (report.outcome == GradeOutcome::Error) {
    return 3;  // could not grade at all (no GL, a crash): not the student's doing
  }
  return report.passed() ? 0 : 1;
}

}  // namespace lightlab
