// The telemetry log's allocator: big blocks start on a 2 MiB boundary (the precondition
// for transparent huge pages), small ones come from operator new, and a vector keeps its
// contents across the reallocations that move it between the two.

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "engine/huge_page_allocator.hpp"
#include "engine/sim.hpp"

namespace quadsim {
namespace {

bool huge_aligned(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % huge_pages::kHugePageBytes == 0; }

TEST(HugePageAllocator, BigBlocksAreHugePageAligned) {
  HugePageAllocator<double> alloc;
  const std::size_t n = 3 * huge_pages::kHugePageBytes / sizeof(double) + 7;  // not a whole number of pages
  double* p = alloc.allocate(n);
  EXPECT_TRUE(huge_aligned(p));
  p[0] = 1.0;
  p[n - 1] = 2.0;  // the last element is mapped
  EXPECT_EQ(p[0] + p[n - 1], 3.0);
  alloc.deallocate(p, n);
}

TEST(HugePageAllocator, LogKeepsItsRowsAcrossGrowth) {
  TelemetryLog log;
  const std::size_t rows = 3 * huge_pages::kHugePageBytes / sizeof(LogRow);  // past the 2 MiB threshold
  for (std::size_t i = 0; i < rows; ++i) {
    LogRow row;
    row.t_s = static_cast<double>(i);
    log.push_back(row);
  }
  EXPECT_TRUE(huge_aligned(log.data()));
  for (std::size_t i = 0; i < rows; ++i) ASSERT_EQ(log[i].t_s, static_cast<double>(i));
  TelemetryLog copy = log;  // copies use the same allocator
  EXPECT_EQ(copy.back().t_s, log.back().t_s);
}

TEST(HugePageAllocator, ImpossibleSizesThrowBadAlloc) {
  HugePageAllocator<LogRow> alloc;
  EXPECT_THROW((void)alloc.allocate(static_cast<std::size_t>(-1) / sizeof(LogRow) + 1), std::bad_array_new_length);
  // 4 EiB: representable, but more than any address space can map.
  EXPECT_THROW((void)alloc.allocate((std::size_t{1} << 62) / sizeof(LogRow)), std::bad_alloc);
}

}  // namespace
}  // namespace quadsim
