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
/// loop. A request waits until the viewer says a frame is on screen
/// (frameShown()), so the first frame of a large model is never delayed by
/// its copy: on 2 cores the copy's build would take one of the cores that
/// llvmpipe draws that frame with. Then, on the desktop, one worker thread
/// takes the requests in order and the frame loop never waits for it; in
/// the browser, which has no threads here, frameShown() builds them on the
/// calling thread.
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

  /// A frame is on screen: the requests made before it start (the desktop's
  /// worker takes them) or are built now (the browser). True when there
  /// were any.
  bool frameShown();

  /// Starts every request so far and blocks until each is built (tests,
  /// benchmarks).
  void waitForAll();

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace lightlab
