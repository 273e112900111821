#include <ink/gpu/range_allocator.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace {

using ink::gpu::RangeAllocator;

struct Range {
    std::uint64_t offset;
    std::uint64_t size;
};

bool overlaps(const Range& a, const Range& b) {
    return a.offset < b.offset + b.size && b.offset < a.offset + a.size;
}

TEST(RangeAllocator, RespectsAlignment) {
    RangeAllocator a(1 << 20);
    for (std::uint64_t align : {1ull, 4ull, 16ull, 256ull, 4096ull, 65536ull}) {
        auto first = a.allocate(3, 1); // misalign the next free offset
        ASSERT_TRUE(first);
        auto off = a.allocate(100, align);
        ASSERT_TRUE(off) << align;
        EXPECT_EQ(*off % align, 0u) << align;
    }
}

TEST(RangeAllocator, RangesNeverOverlapUnderRandomChurn) {
    RangeAllocator a(1 << 16);
    std::mt19937 rng(7);
    std::vector<Range> live;
    for (int step = 0; step < 20000; ++step) {
        if (!live.empty() && (rng() % 3 == 0 || live.size() > 200)) {
            std::size_t i = rng() % live.size();
            a.free(live[i].offset);
            live.erase(live.begin() + static_cast<std::ptrdiff_t>(i));
            continue;
        }
        const std::uint64_t size = 1 + rng() % 700;
        const std::uint64_t align = 1ull << (rng() % 9);
        auto off = a.allocate(size, align);
        if (!off) {
            continue;
        }
        ASSERT_EQ(*off % align, 0u);
        ASSERT_LE(*off + size, a.capacity());
        Range r{*off, size};
        for (const Range& other : live) {
            ASSERT_FALSE(overlaps(r, other)) << "step " << step;
        }
        live.push_back(r);
    }
    for (const Range& r : live) {
        a.free(r.offset);
    }
    EXPECT_EQ(a.used(), 0u);
    EXPECT_EQ(a.allocation_count(), 0u);
    EXPECT_EQ(a.free_range_count(), 1u) << "free ranges must coalesce back into one";
}

TEST(RangeAllocator, ReusesFreedSpace) {
    RangeAllocator a(1024);
    auto x = a.allocate(512, 1);
    auto y = a.allocate(512, 1);
    ASSERT_TRUE(x && y);
    EXPECT_FALSE(a.allocate(1, 1)) << "block is full";
    a.free(*x);
    auto z = a.allocate(256, 1);
    ASSERT_TRUE(z);
    EXPECT_EQ(*z, *x) << "first fit reuses the freed front range";
    a.free(*y);
    a.free(*z);
    auto whole = a.allocate(1024, 1);
    ASSERT_TRUE(whole) << "neighbouring free ranges merge";
    EXPECT_EQ(*whole, 0u);
}

TEST(RangeAllocator, PaddingReturnsWithTheRange) {
    RangeAllocator a(4096);
    auto small = a.allocate(1, 1);
    auto aligned = a.allocate(64, 1024); // padding 1..1023 kept with it
    ASSERT_TRUE(small && aligned);
    EXPECT_EQ(*aligned, 1024u);
    a.free(*aligned);
    a.free(*small);
    EXPECT_EQ(a.used(), 0u);
    EXPECT_EQ(a.free_range_count(), 1u);
}

TEST(RangeAllocator, FailsCleanlyWhenTooLarge) {
    RangeAllocator a(100);
    EXPECT_FALSE(a.allocate(101, 1));
    EXPECT_FALSE(a.allocate(100, 64).has_value() && a.used() > 100);
}

TEST(RangeAllocatorDeath, FreeOfUnknownOffsetAborts) {
    RangeAllocator a(100);
    EXPECT_DEATH(a.free(12), "did not hand out");
}

} // namespace
