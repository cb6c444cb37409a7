#pragma once

#include <cstdint>

namespace motion::test {

/// Counts heap allocations (malloc family and every operator new) made by the calling thread
/// while armed. Linking this library replaces the process's allocator entry points with
/// counting wrappers around glibc's.
void arm_alloc_trap() noexcept;
/// Disarms and returns the allocations counted since arming.
std::uint64_t disarm_alloc_trap() noexcept;
/// Allocations counted so far in the armed window (any thread that armed).
std::uint64_t alloc_trap_count() noexcept;

/// Arms for its lifetime.
class AllocTrapScope {
 public:
  AllocTrapScope() noexcept { arm_alloc_trap(); }
  ~AllocTrapScope() { count_ = disarm_alloc_trap(); }
  AllocTrapScope(const AllocTrapScope&) = delete;
  AllocTrapScope& operator=(const AllocTrapScope&) = delete;
  std::uint64_t count_at_end() const noexcept { return count_; }

 private:
  std::uint64_t count_ = 0;
};

}  // namespace motion::test
