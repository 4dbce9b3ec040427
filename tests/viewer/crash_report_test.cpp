// The crash report: a fatal signal leaves a line naming it and a stack on
// stderr, and the process still dies of that signal (its exit status and
// core dump are what the crash would have given without the report).
#include "viewer/crash_report.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace lightlab {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

TEST(CrashReportTest, AFaultIsNamedWithAStackAndStillKillsTheProcess) {
  if (kSanitized) {
    GTEST_SKIP() << "under AddressSanitizer the sanitizer reports crashes";
  }
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        installCrashReport();
        std::raise(SIGSEGV);
      },
      testing::KilledBySignal(SIGSEGV), "lightlab: crashed \\(signal 11: SEGV\\); the stack, innermost first:\n.*0x");
}

TEST(CrashReportTest, AnAbortIsReportedToo) {
  if (kSanitized) {
    GTEST_SKIP() << "under AddressSanitizer the sanitizer reports crashes";
  }
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        installCrashReport();
        std::abort();
      },
      testing::KilledBySignal(SIGABRT), "lightlab: crashed \\(signal 6: ABRT\\)");
}

}  // namespace
}  // namespace lightlab
