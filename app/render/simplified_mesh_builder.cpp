#include "render/simplified_mesh_builder.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>
#ifndef __EMSCRIPTEN__
#include <thread>
#endif

namespace lightlab {

namespace {

struct Job {
  std::shared_ptr<const TriangleMesh> mesh;
  assets::SimplifyOptions options;
  std::shared_ptr<PendingCopy> result;
};

void build(Job& job) {
  job.result->mesh = assets::simplifiedCopy(*job.mesh, job.options);
  job.result->ready.store(true, std::memory_order_release);
}

}  // namespace

struct SimplifiedMeshBuilder::Impl {
  std::mutex mutex;
  std::condition_variable wake;  // the worker: a job or stop
  std::condition_variable idle;  // waitForAll: the queue ran empty
  std::deque<Job> held;          // requested since the last frame shown: not yet started
  std::deque<Job> jobs;          // for the worker
  bool busy = false;             // the worker holds a job outside the lock
  bool stop = false;
#ifndef __EMSCRIPTEN__
  std::thread worker;

  void run() {
    std::unique_lock lock(mutex);
    for (;;) {
      wake.wait(lock, [this] { return stop || !jobs.empty(); });
      if (stop) {
        return;
      }
      Job job = std::move(jobs.front());
      jobs.pop_front();
      busy = true;
      lock.unlock();
      build(job);
      job = Job();  // the original mesh is let go outside the lock too
      lock.lock();
      busy = false;
      if (jobs.empty()) {
        idle.notify_all();
      }
    }
  }
#endif
};

SimplifiedMeshBuilder::SimplifiedMeshBuilder() : m_impl(std::make_unique<Impl>()) {}

SimplifiedMeshBuilder::~SimplifiedMeshBuilder() {
#ifndef __EMSCRIPTEN__
  {
    std::lock_guard lock(m_impl->mutex);
    m_impl->stop = true;
    m_impl->jobs.clear();
    m_impl->held.clear();
  }
  m_impl->wake.notify_all();
  if (m_impl->worker.joinable()) {
    m_impl->worker.join();
  }
#endif
}

std::shared_ptr<PendingCopy> SimplifiedMeshBuilder::request(std::shared_ptr<const TriangleMesh> mesh,
                                                            const assets::SimplifyOptions& options) {
  auto result = std::make_shared<PendingCopy>();
  {
    std::lock_guard lock(m_impl->mutex);
    m_impl->held.push_back(Job{std::move(mesh), options, result});
  }
  return result;
}

bool SimplifiedMeshBuilder::frameShown() {
  std::unique_lock lock(m_impl->mutex);
  // A copy only its request holds belongs to a model dropped before the frame.
  std::erase_if(m_impl->held, [](const Job& job) { return job.result.use_count() == 1; });
  if (m_impl->held.empty()) {
    return false;
  }
#ifdef __EMSCRIPTEN__
  while (!m_impl->held.empty()) {
    Job job = std::move(m_impl->held.front());
    m_impl->held.pop_front();
    build(job);
  }
#else
  for (Job& job : m_impl->held) {
    m_impl->jobs.push_back(std::move(job));
  }
  m_impl->held.clear();
  if (!m_impl->worker.joinable()) {
    m_impl->worker = std::thread([impl = m_impl.get()] { impl->run(); });
  }
  lock.unlock();
  m_impl->wake.notify_one();
#endif
  return true;
}

void SimplifiedMeshBuilder::waitForAll() {
  frameShown();
#ifndef __EMSCRIPTEN__
  std::unique_lock lock(m_impl->mutex);
  m_impl->idle.wait(lock, [this] { return m_impl->jobs.empty() && !m_impl->busy; });
#endif
}

}  // namespace lightlab
