#include "gl/driver_heap.hpp"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace lightlab::gl {

void keepHeapForDrawing() {
#if defined(__GLIBC__)
  constexpr int kKeptHeapTop = 64 << 20;
  mallopt(M_TRIM_THRESHOLD, kKeptHeapTop);
  // Setting either threshold stops glibc from raising the mmap threshold
  // by itself, which would leave every block of 128 KiB or more (a frame
  // read back for a screenshot or an export, a mesh's vertices) mapped and
  // faulted in anew each time; up to 32 MiB (glibc's own ceiling) they
  // come from the heap and are reused.
  constexpr int kMappedFrom = 32 << 20;
  mallopt(M_MMAP_THRESHOLD, kMappedFrom);
#endif
}

}  // namespace lightlab::gl
