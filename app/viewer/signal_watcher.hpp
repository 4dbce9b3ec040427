#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace lightlab {

/// Turns SIGINT and SIGTERM (Ctrl+C in the terminal, `kill`) into an
/// orderly close, so the scene and layout are saved as on a normal exit.
/// The signals are blocked in every thread started after construction and
/// taken by one thread with sigwait, which calls `onSignal` (from that
/// thread: it must only do thread-safe things, such as set an atomic and
/// wake the event loop). Construct before any other thread starts.
class SignalWatcher {
 public:
  explicit SignalWatcher(std::function<void()> onSignal);
  ~SignalWatcher();
  SignalWatcher(const SignalWatcher&) = delete;
  SignalWatcher& operator=(const SignalWatcher&) = delete;

 private:
  std::function<void()> m_onSignal;
  std::atomic<bool> m_stopping{false};
  std::thread m_thread;
};

}  // namespace lightlab
