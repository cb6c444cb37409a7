#include "tests/support/alloc_trap.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#include "rt/sanitizer.hpp"

// Under ASan or TSan the sanitizer runtime owns the allocator, so the trap listens to its malloc
// hook instead of replacing the entry points; the counting is the same either way.
#define MOTION_ALLOC_TRAP_HOOKED (MOTION_ASAN || MOTION_TSAN)

namespace {

// initial-exec TLS: reading the flag inside malloc must not itself allocate.
thread_local bool armed __attribute__((tls_model("initial-exec"))) = false;
std::atomic<std::uint64_t> counted{0};

inline void note() noexcept {
  if (armed) counted.fetch_add(1, std::memory_order_relaxed);  // a counter, no ordering needed
}

}  // namespace

namespace motion::test {

void arm_alloc_trap() noexcept {
  counted.store(0, std::memory_order_relaxed);
  armed = true;
}

std::uint64_t disarm_alloc_trap() noexcept {
  armed = false;
  return counted.load(std::memory_order_relaxed);
}

std::uint64_t alloc_trap_count() noexcept { return counted.load(std::memory_order_relaxed); }

}  // namespace motion::test

#if MOTION_ALLOC_TRAP_HOOKED

extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, std::size_t),
                                                         void (*)(const volatile void*));

namespace {

void on_malloc(const volatile void*, std::size_t) { note(); }
void on_free(const volatile void*) {}

// Installed before main, so every allocation of the test is seen.
[[maybe_unused]] const int hooks_installed = __sanitizer_install_malloc_and_free_hooks(on_malloc, on_free);

}  // namespace

#else

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {

void* aligned(std::size_t alignment, std::size_t size) {
  note();
  return __libc_memalign(alignment, size);
}

}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  note();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note();
  return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
}

void* operator new(std::size_t size) {
  note();
  if (void* p = __libc_malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return operator new(size, std::nothrow); }
void* operator new(std::size_t size, std::align_val_t al) {
  if (void* p = aligned(static_cast<std::size_t>(al), size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t al) { return operator new(size, al); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }

#endif  // MOTION_ALLOC_TRAP_HOOKED
