#pragma once

namespace lightlab {

/// On a fatal signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) the viewer
/// writes "lightlab: crashed (signal N: name)" and a stack trace to stderr,
/// then dies of the same signal as it would have. Without it a crash leaves
/// nothing behind but an exit status: a lecturer sees the window vanish, and
/// a test that catches it once in a hundred runs cannot say where. Builds
/// with AddressSanitizer keep the sanitizer's own, better report.
void installCrashReport();

}  // namespace lightlab
