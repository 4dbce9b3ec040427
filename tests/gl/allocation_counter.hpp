#pragma once

// Counts the C++ heap allocations (every form of operator new) that the
// current thread makes while an AllocationCount lives. Linked into one test
// binary only (lightlab_hot_path_tests), which replaces the global
// allocation functions with counting ones.

#include <cstddef>

namespace lightlab::testing {

class AllocationCount {
 public:
  AllocationCount();
  ~AllocationCount();
  AllocationCount(const AllocationCount&) = delete;
  AllocationCount& operator=(const AllocationCount&) = delete;

  /// Allocations made by any counting thread since this count began.
  std::size_t sinceStart() const;

 private:
  std::size_t m_start;
};

}  // namespace lightlab::testing
