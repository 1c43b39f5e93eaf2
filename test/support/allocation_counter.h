// Counts heap allocations made by this process while a scope is armed. Linking
// allocation_counter.cpp replaces operator new/delete and malloc/calloc/realloc (through glibc's
// __libc_* entry points), so both C++ and C allocations (Eigen's aligned_malloc) are seen.
// In a sanitizer build (BIPED_SANITIZER_BUILD, see cmake/Sanitizers.cmake) nothing is replaced:
// allocations are counted through the sanitizer's malloc hook instead, so the tests still run.
#pragma once

#include <cstdint>

namespace biped::test {

std::uint64_t allocationCount();        // the whole process
std::uint64_t threadAllocationCount();  // the calling thread only

// Counts allocations made by the calling thread while it lives (other threads, such as an LCM
// receive thread, are not counted: the control loop is what must not allocate).
class AllocationScope {
 public:
  AllocationScope();
  ~AllocationScope();
  std::uint64_t allocations() const;

 private:
  std::uint64_t start_;
};

}  // namespace biped::test
