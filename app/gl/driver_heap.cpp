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
#endif
}

}  // namespace lightlab::gl
