#pragma once

#include "assets/mesh_simplification.hpp"

#include "lightlab/mesh.hpp"

#include <atomic>
#include <memory>
#include <optional>

namespace lightlab {

/// One simplified copy on its way: `ready` turns true once `mesh` holds the
/// copy (or stays empty: the mesh could not be simplified). Read `mesh` only
/// after `ready` reads true; it is not written again afterwards.
struct PendingCopy {
  std::atomic<bool> ready{false};
  std::optional<TriangleMesh> mesh;
};

/// Builds simplified copies (assets/mesh_simplification) away from the frame
/// loop. On the desktop one worker thread, started with the first request,
/// takes the requests in order; the frame loop never waits for it. In the
/// browser, which has no threads here, runPending() builds them on the
/// calling thread: the viewer calls it after a frame is on screen, so the
/// first frame of a large model is never delayed by its copy.
///
/// A request holds the original mesh by shared ownership, so dropping a
/// model (a reload, another tessellation) while its copy is built is safe:
/// the copy is finished and then dropped with the last PendingCopy.
class SimplifiedMeshBuilder {
 public:
  SimplifiedMeshBuilder();
  ~SimplifiedMeshBuilder();  ///< waits for the copy being built, drops the rest
  SimplifiedMeshBuilder(const SimplifiedMeshBuilder&) = delete;
  SimplifiedMeshBuilder& operator=(const SimplifiedMeshBuilder&) = delete;

  std::shared_ptr<PendingCopy> request(std::shared_ptr<const TriangleMesh> mesh,
                                       const assets::SimplifyOptions& options);

  /// Builds the requests not yet built on this thread when there is no
  /// worker (the browser); true when it built any. A no-op on the desktop.
  bool runPending();

  /// Blocks until every request so far is built (tests, benchmarks).
  void waitForAll();

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lightlab
