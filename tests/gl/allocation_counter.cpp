#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

// The replaceable global allocation functions of this test binary only
// ([new.delete]): each forwards to malloc or aligned_alloc and counts the
// allocations the counting thread makes. Mesa's own (C) allocations do not
// pass through here; the renderer's C++ ones all do.

namespace lightlab::testing {
namespace {

thread_local bool t_counting = false;
std::atomic<std::size_t> g_allocations{0};

void* allocate(std::size_t size, std::size_t alignment) {
  if (t_counting) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (size == 0) {
    size = 1;
  }
  void* p = nullptr;
  if (alignment <= alignof(std::max_align_t)) {
    p = std::malloc(size);
  } else {
    // aligned_alloc wants a size that is a multiple of the alignment.
    p = std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
  }
  return p;
}

}  // namespace

AllocationCount::AllocationCount() : m_start(g_allocations.load()) {
  t_counting = true;
}

AllocationCount::~AllocationCount() {
  t_counting = false;
}

std::size_t AllocationCount::sinceStart() const {
  return g_allocations.load() - m_start;
}

}  // namespace lightlab::testing

using lightlab::testing::allocate;

void* operator new(std::size_t size) {
  if (void* p = allocate(size, alignof(std::max_align_t))) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  if (void* p = allocate(size, static_cast<std::size_t>(alignment))) {
    return p;
  }
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return operator new(size, alignment);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size, alignof(std::max_align_t));
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size, alignof(std::max_align_t));
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocate(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocate(size, static_cast<std::size_t>(alignment));
}

void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
