#include "viewer/crash_report.hpp"

#include <array>
#include <csignal>
#include <cstring>

#include <execinfo.h>
#include <unistd.h>

namespace lightlab {

namespace {

constexpr std::array kFatalSignals{SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// Only async-signal-safe calls from here on: write(2), backtrace_symbols_fd
// (which writes without malloc), signal and raise.
void writeText(const char* text) {
  const ssize_t ignored = write(STDERR_FILENO, text, std::strlen(text));
  static_cast<void>(ignored);
}

void writeNumber(int value) {
  char digits[12];
  int length = 0;
  unsigned magnitude = value < 0 ? 0U - static_cast<unsigned>(value) : static_cast<unsigned>(value);
  do {
    digits[length++] = static_cast<char>('0' + magnitude % 10);
    magnitude /= 10;
  } while (magnitude > 0 && length < 11);
  char text[13];
  int at = 0;
  if (value < 0) {
    text[at++] = '-';
  }
  while (length > 0) {
    text[at++] = digits[--length];
  }
  text[at] = '\0';
  writeText(text);
}

void onFatalSignal(int signal) {
  writeText("lightlab: crashed (signal ");
  writeNumber(signal);
  writeText(": ");
  writeText(sigabbrev_np(signal) ? sigabbrev_np(signal) : "?");
  writeText("); the stack, innermost first:\n");
  std::array<void*, 64> frames{};
  // backtrace() loads libgcc on its first call, which is not safe here:
  // installCrashReport calls it once beforehand.
  const int count = backtrace(frames.data(), static_cast<int>(frames.size()));
  backtrace_symbols_fd(frames.data(), count, STDERR_FILENO);
  // Die of the same signal, so the exit status and any core dump are the
  // ones the crash would have given.
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

void installCrashReport() {
#if defined(__SANITIZE_ADDRESS__)
  return;  // the sanitizer's handler reports better
#else
  std::array<void*, 1> warm{};
  backtrace(warm.data(), 1);
  for (const int signal : kFatalSignals) {
    struct sigaction action {};
    action.sa_handler = onFatalSignal;
    sigemptyset(&action.sa_mask);
    // The handler runs once: a second fault inside it ends the process.
    action.sa_flags = SA_RESETHAND;
    sigaction(signal, &action, nullptr);
  }
#endif
}

}  // namespace lightlab
