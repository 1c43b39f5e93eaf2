#include "support/allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(BIPED_SANITIZER_BUILD)
// Sanitizer build: ASan/TSan own malloc and operator new, so replacing them here would bypass (or
// fight) the sanitizer's allocator. Count through the sanitizer's allocation hook instead; it sees
// malloc/calloc/realloc/new from every thread, like the replacement below does.
// Declared here: GCC does not ship <sanitizer/allocator_interface.h> (clang does); the function is
// in libasan and libtsan of both.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));

namespace {
std::atomic<std::uint64_t> g_allocations{0};
thread_local std::uint64_t t_allocations = 0;
void onSanitizerMalloc(const volatile void*, std::size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_allocations;
}
void onSanitizerFree(const volatile void*) {}
const bool g_hooks_installed = [] {
  __sanitizer_install_malloc_and_free_hooks(&onSanitizerMalloc, &onSanitizerFree);
  return true;
}();
}  // namespace

#else  // !BIPED_SANITIZER_BUILD

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<std::uint64_t> g_allocations{0};
thread_local std::uint64_t t_allocations = 0;  // trivially initialized: safe inside malloc
void count() {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_allocations;
}
}  // namespace

extern "C" {
void* malloc(std::size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  count();
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  count();
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}

void* operator new(std::size_t n) {
  void* p = malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return malloc(n == 0 ? 1 : n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return malloc(n == 0 ? 1 : n); }
void operator delete(void* p) noexcept { free(p); }
void operator delete[](void* p) noexcept { free(p); }
void operator delete(void* p, std::size_t) noexcept { free(p); }
void operator delete[](void* p, std::size_t) noexcept { free(p); }

#endif  // BIPED_SANITIZER_BUILD

namespace biped::test {

std::uint64_t allocationCount() { return g_allocations.load(std::memory_order_relaxed); }
std::uint64_t threadAllocationCount() { return t_allocations; }

AllocationScope::AllocationScope() : start_(threadAllocationCount()) {}
AllocationScope::~AllocationScope() = default;
std::uint64_t AllocationScope::allocations() const { return threadAllocationCount() - start_; }

}  // namespace biped::test
