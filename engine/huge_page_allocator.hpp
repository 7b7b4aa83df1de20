#pragma once
// An allocator for big append-only buffers (the telemetry log, SimData::log): blocks of
// 2 MiB or more are mapped on a 2 MiB boundary and advised MADV_HUGEPAGE, so that Linux
// backs them with transparent huge pages, one page fault per 2 MiB instead of per 4 KiB.
//
// Why: the first write to a page is a fault, and on the 2-core CI machines (virtualised)
// a 4 KiB fault costs about 10 us. A 100 Hz log row is 336 B, so the faults alone were
// ~1 us per row, a tenth of the cost of a 1 kHz tick (bench/bench_engine, (b)). Where
// transparent huge pages are off, the advice is ignored and this is a plain mmap.
// Smaller blocks come from operator new as usual. For element types that own no heap
// memory (trivially destructible): LeakSanitizer does not look for pointers in mappings.

#include <cstddef>
#include <new>
#include <type_traits>

namespace quadsim {

namespace huge_pages {
inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;
void* allocate(std::size_t bytes);  // throws std::bad_alloc
void deallocate(void* p, std::size_t bytes) noexcept;
}  // namespace huge_pages

template <class T>
struct HugePageAllocator {
  using value_type = T;
  static_assert(alignof(T) <= __STDCPP_DEFAULT_NEW_ALIGNMENT__, "over-aligned types are not supported");
  static_assert(std::is_trivially_destructible_v<T>, "elements must own no heap memory");

  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(huge_pages::allocate(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { huge_pages::deallocate(p, n * sizeof(T)); }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace quadsim
