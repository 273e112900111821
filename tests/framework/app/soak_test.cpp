// Soak: the App renders a scene headless for many frames (every per-frame path: draw list,
// transient descriptor sets, timestamps, HUD buffers, readback requests) and neither resident
// memory nor the live Vulkan objects may grow once warmed up. See docs/perf.md ("Soak").
// Validation stays off: the layer's own bookkeeping is not the engine's memory.
//   INK_SOAK_FRAMES=N    frames (default 20000)
//   INK_SOAK_SCENE=FILE  level or glTF (default the demo level; "style-mix": the cheap style-mix
//                        scene, about 8x faster)
#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/gpu/vulkan/context.hpp>
#include <ink/styles/builtin.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

namespace {

using namespace ink;

constexpr std::uint32_t WARMUP_FRAMES = 500;
constexpr std::int64_t MAX_RSS_GROWTH_KB = 1024;
/// Growth allowed in one quarter when the other holds a step: a leak of 13 bytes a frame exceeds
/// it in both (5,000 frames each).
constexpr std::int64_t MAX_STEADY_KB = 64;

// Resident set size of this process in KiB (VmRSS of /proc/self/status).
std::int64_t resident_kb() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmRSS:", 0) == 0) {
            return std::strtoll(line.c_str() + 6, nullptr, 10);
        }
    }
    return -1;
}

std::uint32_t soak_frames() {
    const char* env = std::getenv("INK_SOAK_FRAMES");
    const long n = env != nullptr ? std::strtol(env, nullptr, 10) : 20000;
    return static_cast<std::uint32_t>(std::clamp<long>(n, WARMUP_FRAMES + 100, 100000000));
}

std::filesystem::path soak_scene() {
    const char* env = std::getenv("INK_SOAK_SCENE");
    if (env == nullptr || *env == '\0' || std::string(env) == "demo") {
        return app::default_level_path();
    }
    if (std::string(env) == "style-mix") {
        return std::filesystem::path(INK_SOURCE_DIR) / "assets/scenes/style-mix.gltf";
    }
    return env;
}

TEST(Soak, MemoryAndLiveObjectsStayFlat) {
    if (!std::filesystem::exists("/proc/self/status")) {
        GTEST_SKIP() << "no /proc/self/status to read resident memory from";
    }
    app::AppOptions options;
    options.size = {64, 64};
    options.hud = true; // its vertex buffers are refilled every frame
    options.pipeline_cache = "none";
    auto created = app::App::create(options);
    if (!created) {
        GTEST_SKIP() << created.error().message;
    }
    app::App& app = **created;
    app.add_plugin(styles::BuiltinStyles{});
    const std::filesystem::path scene = soak_scene();
    auto level = app::load_scene_file(app, scene);
    ASSERT_TRUE(level) << level.error().message;
    ASSERT_TRUE(app.prepare());

    const std::uint32_t frames = soak_frames();
    // Warm-up is the first half (at least WARMUP_FRAMES): with 500 warm-up frames the same build
    // grew by 48 to 2004 KiB from run to run (one-off steps, not a slope); a leak of 100 bytes a
    // frame still fails over the second half.
    const std::uint32_t warmup = std::max(WARMUP_FRAMES, frames / 2);
    std::int64_t rss_warm = 0;
    std::int64_t rss_mid = 0; ///< half-way through the measured frames
    gpu::LiveObjects warm{};
    gpu::LiveObjects most{};
    std::uint32_t readbacks = 0;
    std::uint64_t gpu_samples = 0;
    std::optional<std::uint64_t> last_sample;
    const auto start = std::chrono::steady_clock::now();
    for (std::uint32_t i = 0; i < frames; ++i) {
        // A screenshot every 100 frames: the readback path's buffers are made once.
        if (i % 100 == 0) {
            app.offscreen()->request_readback();
        }
        auto more = app.frame();
        ASSERT_TRUE(more) << more.error().message;
        if (app.offscreen()->take_readback()) {
            ++readbacks;
        }
        if (const auto& s = app.profiler().last_gpu_sample(); s && s->serial != last_sample) {
            last_sample = s->serial;
            ++gpu_samples;
        }
        const gpu::LiveObjects live = app.device().live_objects();
        if (i + 1 == warmup + (frames - warmup) / 2) {
            rss_mid = resident_kb();
        }
        if (i + 1 == warmup) {
            rss_warm = resident_kb();
            warm = live;
            most = live;
        } else if (i + 1 > warmup) {
            most.memory_allocations = std::max(most.memory_allocations, live.memory_allocations);
            most.descriptor_sets = std::max(most.descriptor_sets, live.descriptor_sets);
            most.buffers = std::max(most.buffers, live.buffers);
            most.images = std::max(most.images, live.images);
        }
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::int64_t rss_end = resident_kb();
    std::printf("soak: %u frames of %s at 64x64 in %.1f s (%.2f ms/frame); resident %lld KiB "
                "after %u warm-up frames, %lld KiB at the end (%+lld KiB); VkDeviceMemory %u "
                "(max %u), descriptor sets %u (max %u), buffers %u, images %u; %u readbacks, %llu "
                "GPU samples\n",
                frames, scene.filename().c_str(), seconds, 1000.0 * seconds / frames,
                static_cast<long long>(rss_warm), warmup, static_cast<long long>(rss_end),
                static_cast<long long>(rss_end - rss_warm), warm.memory_allocations,
                most.memory_allocations, warm.descriptor_sets, most.descriptor_sets, warm.buffers,
                warm.images, readbacks, static_cast<unsigned long long>(gpu_samples));

    // A leak grows in both quarters of the measured frames; a one-off step of the allocator
    // (seen: exactly 1024 KiB once in a few runs) in one only.
    const std::int64_t first = rss_mid - rss_warm;
    const std::int64_t second = rss_end - rss_mid;
    EXPECT_TRUE(rss_end - rss_warm < MAX_RSS_GROWTH_KB || std::min(first, second) < MAX_STEADY_KB)
        << "resident memory grew after warm-up: +" << first << " KiB, then +" << second << " KiB";
    EXPECT_EQ(most.memory_allocations, warm.memory_allocations);
    EXPECT_EQ(most.descriptor_sets, warm.descriptor_sets);
    EXPECT_EQ(most.buffers, warm.buffers);
    EXPECT_EQ(most.images, warm.images);
    EXPECT_GT(warm.descriptor_sets, 0u);
    // Every per-frame path ran: readbacks came back and GPU timestamps were collected.
    EXPECT_GE(readbacks, frames / 100 - 1);
    if (app.device().info().timestamps) {
        EXPECT_GT(gpu_samples, frames / 2);
    }
    EXPECT_GT(app.renderer().scene_stats().draws, 0u);
}

} // namespace
