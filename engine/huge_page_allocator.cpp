#include "engine/huge_page_allocator.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace quadsim::huge_pages {

namespace {

// The next multiple of the huge page size: of a byte count, or of an address.
std::uintptr_t round_up(std::uintptr_t n) { return (n + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes; }

}  // namespace

void* allocate(std::size_t bytes) {
  if (bytes < kHugePageBytes) return ::operator new(bytes);
  // Map one huge page more than needed, then unmap the unaligned head and the tail, so
  // that the block starts on a 2 MiB boundary: only aligned 2 MiB extents can be huge.
  const std::size_t size = round_up(bytes);
  void* raw = mmap(nullptr, size + kHugePageBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = round_up(start);
  const std::size_t head = aligned - start, tail = kHugePageBytes - head;
  if (head > 0) munmap(raw, head);
  if (tail > 0) munmap(reinterpret_cast<void*>(aligned + size), tail);
  void* block = reinterpret_cast<void*>(aligned);
  madvise(block, size, MADV_HUGEPAGE);  // advice only: failure leaves ordinary pages
  return block;
}

void deallocate(void* p, std::size_t bytes) noexcept {
  if (bytes < kHugePageBytes) {
    ::operator delete(p);
  } else {
    munmap(p, round_up(bytes));
  }
}

}  // namespace quadsim::huge_pages
