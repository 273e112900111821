#include <ink/gpu/retire_list.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace {

using ink::gpu::FrameSerials;
using ink::gpu::RetireList;

TEST(RetireList, DestroysOnlyCompletedFrames) {
    RetireList<int> list;
    list.push(1, 10);
    list.push(2, 20);
    list.push(2, 21);
    list.push(4, 40);
    std::vector<int> destroyed;
    auto record = [&](int v) { destroyed.push_back(v); };
    EXPECT_EQ(list.collect(0, record), 0u);
    EXPECT_EQ(list.collect(2, record), 3u);
    EXPECT_EQ(destroyed, (std::vector<int>{10, 20, 21}));
    EXPECT_EQ(list.size(), 1u);
    EXPECT_EQ(list.collect(3, record), 0u) << "frame 4 is not complete yet";
    EXPECT_EQ(list.flush(record), 1u);
    EXPECT_TRUE(list.empty());
    EXPECT_EQ(destroyed.back(), 40);
}

// With two frames in flight, a resource released while recording frame N may still be read by
// frame N-1 on the GPU and by frame N itself: it goes only after frame N completes.
TEST(RetireList, TwoFramesInFlightKeepResourcesAliveLongEnough) {
    FrameSerials serials;
    RetireList<int> list;
    std::vector<int> destroyed;
    auto record = [&](int v) { destroyed.push_back(v); };
    std::uint64_t submitted[2] = {0, 0};
    for (int frame = 1; frame <= 6; ++frame) {
        const std::uint64_t serial = serials.begin();
        const auto slot = serial % 2;
        // Waiting on the slot's fence proves frame serial-2 done.
        if (submitted[slot] != 0) {
            serials.completed(submitted[slot]);
        }
        list.collect(serials.last_completed(), record);
        if (frame == 3) {
            list.push(serials.current(), 3);
        }
        if (frame == 4) {
            EXPECT_TRUE(destroyed.empty()) << "frame 3 may still be on the GPU";
        }
        submitted[slot] = serial;
    }
    // Frame 5 began after frame 3 completed.
    EXPECT_EQ(destroyed, (std::vector<int>{3}));
}

} // namespace
