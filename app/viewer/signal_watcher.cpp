#include "viewer/signal_watcher.hpp"

#include <csignal>

#include <pthread.h>

namespace lightlab {

namespace {
sigset_t watchedSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}
}  // namespace

SignalWatcher::SignalWatcher(std::function<void()> onSignal) : m_onSignal(std::move(onSignal)) {
  const sigset_t set = watchedSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  m_thread = std::thread([this] {
    const sigset_t waitFor = watchedSignals();
    while (true) {
      int signal = 0;
      if (sigwait(&waitFor, &signal) != 0 || m_stopping.load()) {
        return;
      }
      if (m_onSignal) {
        m_onSignal();
      }
    }
  });
}

SignalWatcher::~SignalWatcher() {
  m_stopping.store(true);
  // SIGTERM is blocked in every thread and the watcher waits for it with
  // sigwait: this wakes the watcher, it does not kill it.
  pthread_kill(m_thread.native_handle(), SIGTERM);  // NOLINT(bugprone-bad-signal-to-kill-thread)
  m_thread.join();
}

}  // namespace lightlab
