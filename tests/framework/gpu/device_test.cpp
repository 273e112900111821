// GPU tests of the Vulkan core on lavapipe with validation on (see ink/test/gpu_fixture.hpp).
#include <ink/core/log.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/readback.hpp>
#include <ink/gpu/vulkan/device_impl.hpp>
#include <ink/test/gpu_fixture.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace {

using namespace ink::gpu;

class Device : public ink::test::GpuTest {
  protected:
    ImageId make_target(std::uint32_t w, std::uint32_t h) {
        auto img = device().create_image(
            {w, h, 1, 1, Format::RGBA8Unorm,
             IMAGE_COLOR_ATTACHMENT | IMAGE_TRANSFER_SRC | IMAGE_SAMPLED, "target"});
        EXPECT_TRUE(img);
        return *img;
    }
    PipelineId fullscreen(const char* frag) {
        PipelineDesc d;
        d.name = frag;
        d.vertex_shader = "test_fullscreen.vert.spv";
        d.fragment_shader = frag;
        d.vertex_layout = VertexLayout::None;
        d.cull = CullMode::None;
        d.depth_test = false;
        d.depth_write = false;
        d.color_formats[0] = Format::RGBA8Unorm;
        auto p = device().create_pipeline(d);
        EXPECT_TRUE(p) << (p ? "" : p.error().message);
        return p ? *p : PipelineId{};
    }
};

TEST_F(Device, ReportsLavapipeOrARealDevice) {
    DeviceInfo info = device().info();
    EXPECT_FALSE(info.name.empty());
    EXPECT_TRUE(device().validation_enabled());
    EXPECT_EQ(info.api_version.substr(0, 2), "1.");
}

TEST_F(Device, SubAllocatesManyBuffersFromFewBlocks) {
    DeviceImpl& d = device().impl();
    const auto before = d.allocator->stats();
    std::vector<BufferId> ids;
    for (int i = 0; i < 200; ++i) {
        auto b =
            device().create_buffer({std::uint64_t(1000 + i * 37), BUFFER_VERTEX | BUFFER_STORAGE,
                                    MemoryUsage::GpuOnly, "b"});
        ASSERT_TRUE(b);
        ids.push_back(*b);
    }
    const auto after = d.allocator->stats();
    EXPECT_LE(after.device_allocations_total - before.device_allocations_total, 2u)
        << "buffers must share memory blocks, not get one vkAllocateMemory each";
    // Alignment and no overlap within each VkDeviceMemory.
    struct R {
        VkDeviceMemory m;
        std::uint64_t off, size;
    };
    std::vector<R> ranges;
    for (BufferId id : ids) {
        BufferSlot& s = d.buffer(id);
        VkMemoryRequirements req{};
        vkGetBufferMemoryRequirements(d.device, s.buffer, &req);
        EXPECT_EQ(s.memory.offset % req.alignment, 0u);
        EXPECT_GE(s.memory.size, req.size);
        ranges.push_back({s.memory.memory, s.memory.offset, s.memory.size});
    }
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        for (std::size_t j = i + 1; j < ranges.size(); ++j) {
            if (ranges[i].m == ranges[j].m) {
                EXPECT_TRUE(ranges[i].off + ranges[i].size <= ranges[j].off ||
                            ranges[j].off + ranges[j].size <= ranges[i].off);
            }
        }
    }
    for (BufferId id : ids) {
        device().destroy(id);
    }
    device().wait_idle();
    EXPECT_EQ(d.allocator->stats().allocations, before.allocations) << "all ranges returned";
}

TEST_F(Device, LargeRequestsGetDedicatedBlocks) {
    DeviceImpl& d = device().impl();
    const auto before = d.allocator->stats();
    auto big = device().create_buffer(
        {d.allocator->block_size(), BUFFER_STORAGE, MemoryUsage::GpuOnly, "big"});
    ASSERT_TRUE(big);
    EXPECT_EQ(d.allocator->stats().blocks, before.blocks + 1);
    device().destroy(*big);
    device().wait_idle();
    EXPECT_EQ(d.allocator->stats().blocks, before.blocks) << "dedicated block released";
}

TEST_F(Device, ClearAndDrawReadBackExactColours) {
    ImageId target = make_target(64, 32);
    PipelineId pipe = fullscreen("test_color.frag.spv");
    auto cmd = device().begin_frame();
    ASSERT_TRUE(cmd);
    PassDesc clear;
    clear.colors[0] = {target, LoadOp::Clear, {0.0f, 0.0f, 1.0f, 1.0f}};
    clear.color_count = 1;
    (*cmd)->begin_pass(clear);
    (*cmd)->end_pass();
    PassDesc left_half;
    left_half.colors[0] = {target, LoadOp::Load};
    left_half.color_count = 1;
    left_half.extent = {32, 32}; // render area: the left half keeps the draw, the right the clear
    (*cmd)->begin_pass(left_half);
    (*cmd)->bind_pipeline(pipe);
    const float red[4] = {1.0f, 0.0f, 0.0f, 1.0f};
    (*cmd)->push_constants(red, sizeof(red));
    (*cmd)->draw(3);
    (*cmd)->end_pass();
    EXPECT_EQ((*cmd)->stats().draws, 1u);
    EXPECT_EQ((*cmd)->stats().pipeline_binds, 1u);
    ASSERT_TRUE(device().submit_frame());
    auto pixels = read_image(device(), target);
    ASSERT_TRUE(pixels);
    ASSERT_EQ(pixels->bytes.size(), 64u * 32u * 4u);
    const std::uint8_t* left = &pixels->bytes[(10 * 64 + 5) * 4];
    const std::uint8_t* right = &pixels->bytes[(10 * 64 + 50) * 4];
    EXPECT_EQ((std::array<int, 3>{left[0], left[1], left[2]}), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ((std::array<int, 3>{right[0], right[1], right[2]}), (std::array<int, 3>{0, 0, 255}));
}

TEST_F(Device, ObjectSetsReadTheBlockAtEachDrawsDynamicOffset) {
    // Two blocks, one alignment apart, in one buffer and one set: each half of the target is
    // drawn with the set bound at another offset and shows that block's colour.
    const std::uint32_t stride = std::max<std::uint32_t>(16, device().uniform_offset_alignment());
    auto buffer =
        device().create_buffer({2 * stride, BUFFER_UNIFORM, MemoryUsage::Upload, "objects"});
    ASSERT_TRUE(buffer);
    const float colors[2][4] = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f}};
    auto* mapped = static_cast<std::byte*>(device().mapped(*buffer));
    std::memcpy(mapped, colors[0], sizeof(colors[0]));
    std::memcpy(mapped + stride, colors[1], sizeof(colors[1]));
    const SetWrite write = SetWrite::of_buffer(0, *buffer, 0, sizeof(colors[0]));
    auto set = device().create_set(SET_OBJECT, std::span(&write, 1));
    ASSERT_TRUE(set);
    ImageId target = make_target(64, 32);
    PipelineId pipe = fullscreen("test_object.frag.spv");
    auto cmd = device().begin_frame();
    ASSERT_TRUE(cmd);
    for (std::uint32_t half = 0; half < 2; ++half) {
        PassDesc pass;
        pass.colors[0] = {target, half == 0 ? LoadOp::Clear : LoadOp::Load};
        pass.color_count = 1;
        (*cmd)->begin_pass(pass);
        (*cmd)->bind_pipeline(pipe);
        (*cmd)->set_scissor(static_cast<std::int32_t>(half * 32), 0, 32, 32);
        (*cmd)->bind_set(SET_OBJECT, *set, half * stride);
        (*cmd)->draw(3);
        (*cmd)->end_pass();
    }
    ASSERT_TRUE(device().submit_frame());
    auto pixels = read_image(device(), target);
    ASSERT_TRUE(pixels);
    const std::uint8_t* left = &pixels->bytes[(10 * 64 + 5) * 4];
    const std::uint8_t* right = &pixels->bytes[(10 * 64 + 50) * 4];
    EXPECT_EQ((std::array<int, 3>{left[0], left[1], left[2]}), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ((std::array<int, 3>{right[0], right[1], right[2]}), (std::array<int, 3>{0, 255, 0}));
    device().destroy(*set);
    device().destroy(*buffer);
}

TEST_F(Device, OnlyTheObjectSlotTakesADynamicOffset) {
    auto material = device().create_set(SET_MATERIAL, {});
    ASSERT_TRUE(material);
    auto cmd = device().begin_frame();
    ASSERT_TRUE(cmd);
    EXPECT_DEATH((*cmd)->bind_set(SET_MATERIAL, *material, 16), "only SET_OBJECT");
    ASSERT_TRUE(device().submit_frame());
    device().destroy(*material);
}

TEST_F(Device, UploadsTextureWithMipChain) {
    const std::uint32_t size = 16;
    auto tex = device().create_image({size, size, 1, 0, Format::RGBA8Unorm, IMAGE_SAMPLED, "tex"});
    ASSERT_TRUE(tex);
    // Checkerboard of black and white: every lower mip averages to mid grey.
    std::vector<std::byte> texels(size * size * 4);
    for (std::uint32_t y = 0; y < size; ++y) {
        for (std::uint32_t x = 0; x < size; ++x) {
            const auto v = static_cast<std::byte>(((x + y) & 1) != 0 ? 255 : 0);
            for (int c = 0; c < 3; ++c) {
                texels[(y * size + x) * 4 + c] = v;
            }
            texels[(y * size + x) * 4 + 3] = std::byte{255};
        }
    }
    ASSERT_TRUE(device().write_image(*tex, texels, 0, 0, true));
    ASSERT_TRUE(device().flush_uploads());
    auto sampler = device().create_sampler({});
    ASSERT_TRUE(sampler);
    ImageId target = make_target(8, 8);
    PipelineId pipe = fullscreen("test_texture.frag.spv");
    auto cmd = device().begin_frame();
    ASSERT_TRUE(cmd);
    PassDesc pass;
    pass.colors[0] = {target};
    pass.color_count = 1;
    (*cmd)->begin_pass(pass);
    (*cmd)->bind_pipeline(pipe);
    SetWrite write = SetWrite::of_image(0, *tex, *sampler);
    (*cmd)->bind_transient_set(SET_PASS, std::span(&write, 1));
    const float lod = 2.0f;
    (*cmd)->push_constants(&lod, sizeof(lod));
    (*cmd)->draw(3);
    (*cmd)->end_pass();
    ASSERT_TRUE(device().submit_frame());
    auto pixels = read_image(device(), target);
    ASSERT_TRUE(pixels);
    for (std::size_t i = 0; i < pixels->bytes.size(); i += 4) {
        EXPECT_NEAR(pixels->bytes[i], 128, 3) << "mip 2 of a checkerboard is grey";
    }
}

TEST_F(Device, DestructionIsDeferredUntilTheFrameCompletes) {
    DeviceImpl& d = device().impl();
    auto buffer = device().create_buffer({256, BUFFER_VERTEX, MemoryUsage::GpuOnly, "vb"});
    ASSERT_TRUE(buffer);
    ImageId target = make_target(8, 8);
    auto cmd = device().begin_frame();
    ASSERT_TRUE(cmd);
    PassDesc pass;
    pass.colors[0] = {target};
    pass.color_count = 1;
    (*cmd)->begin_pass(pass);
    (*cmd)->bind_vertex_buffer(*buffer);
    (*cmd)->end_pass();
    device().destroy(*buffer); // still referenced by the recorded frame
    EXPECT_EQ(d.retired_buffers.size(), 1u);
    ASSERT_TRUE(device().submit_frame());
    // The next frame uses the other slot and cannot know frame 1 is done.
    ASSERT_TRUE(device().begin_frame());
    EXPECT_EQ(d.retired_buffers.size(), 1u) << "frame 1 may still be executing";
    ASSERT_TRUE(device().submit_frame());
    // Frame 3 waits on frame 1's fence, then destroys what frame 1 held.
    ASSERT_TRUE(device().begin_frame());
    EXPECT_EQ(d.retired_buffers.size(), 0u);
    ASSERT_TRUE(device().submit_frame());
    device().wait_idle();
}

TEST_F(Device, StaleHandlesAreDetected) {
    auto buffer = device().create_buffer({64, BUFFER_UNIFORM, MemoryUsage::Upload, "ub"});
    ASSERT_TRUE(buffer);
    device().destroy(*buffer);
    EXPECT_DEATH((void)device().buffer_size(*buffer), "stale");
}

TEST_F(Device, PipelinesAreMemoisedByDescription) {
    const auto before = device().pipelines_created();
    PipelineId a = fullscreen("test_color.frag.spv");
    PipelineId b = fullscreen("test_color.frag.spv");
    EXPECT_EQ(a, b);
    EXPECT_EQ(device().pipelines_created(), before + 1);
    PipelineId c = fullscreen("test_texture.frag.spv");
    EXPECT_NE(a, c);
}

TEST_F(Device, MissingShaderIsAClearError) {
    PipelineDesc d;
    d.vertex_shader = "nope.vert.spv";
    d.fragment_shader = "test_color.frag.spv";
    auto p = device().create_pipeline(d);
    ASSERT_FALSE(p);
    EXPECT_NE(p.error().message.find("nope.vert.spv"), std::string::npos);
}

TEST_F(Device, TimestampsArriveTwoFramesLater) {
    if (!device().info().timestamps) {
        GTEST_SKIP() << "device has no timestamp support";
    }
    ImageId target = make_target(32, 32);
    PipelineId pipe = fullscreen("test_color.frag.spv");
    std::vector<CompletedTimestamps> seen;
    for (int frame = 0; frame < 6; ++frame) {
        auto cmd = device().begin_frame();
        ASSERT_TRUE(cmd);
        if (auto t = device().take_completed_timestamps()) {
            seen.push_back(*t);
        }
        (*cmd)->write_timestamp();
        PassDesc pass;
        pass.colors[0] = {target};
        pass.color_count = 1;
        (*cmd)->begin_pass(pass);
        (*cmd)->bind_pipeline(pipe);
        const float c[4] = {1, 1, 1, 1};
        (*cmd)->push_constants(c, sizeof(c));
        (*cmd)->draw(3);
        (*cmd)->end_pass();
        (*cmd)->write_timestamp();
        ASSERT_TRUE(device().submit_frame());
    }
    device().wait_idle();
    ASSERT_GE(seen.size(), 3u);
    for (const CompletedTimestamps& t : seen) {
        ASSERT_EQ(t.ticks.size(), 2u);
        EXPECT_GE(t.ticks[1], t.ticks[0]);
    }
    EXPECT_EQ(seen.front().serial, 1u) << "frame 3 reads frame 1's queries";
}

TEST(DeviceCache, PipelineCacheIsSavedAndReloaded) {
    const auto dir = std::filesystem::temp_directory_path() / "inkwell-cache-test";
    std::filesystem::remove_all(dir);
    const auto path = dir / "pipelines.bin";
    for (int run = 0; run < 2; ++run) {
        DeviceOptions options;
        options.pipeline_cache = path;
        auto dev = ink::gpu::Device::create(options);
        if (!dev) {
            GTEST_SKIP() << dev.error().message;
        }
        PipelineDesc d;
        d.vertex_shader = "test_fullscreen.vert.spv";
        d.fragment_shader = "test_color.frag.spv";
        d.vertex_layout = VertexLayout::None;
        d.color_formats[0] = Format::RGBA8Unorm;
        ASSERT_TRUE((*dev)->create_pipeline(d));
        if (run == 1) {
            EXPECT_TRUE(std::filesystem::exists(path));
        }
    }
    EXPECT_GT(std::filesystem::file_size(path), 16u);
    std::filesystem::remove_all(dir);
}

// Issue 13: with VK_INSTANCE_LAYERS naming the validation layer (how many people turn it on),
// the loader's informational notes about the variable are not validation messages; a real one
// still counts.
TEST(DeviceValidation, LoaderNotesAreNotCountedButLayerMessagesAre) {
    ::setenv("VK_INSTANCE_LAYERS", "VK_LAYER_KHRONOS_validation", 1);
    DeviceOptions options;
    options.validation = true;
    options.pipeline_cache = "none";
    auto dev = ink::gpu::Device::create(options);
    ::unsetenv("VK_INSTANCE_LAYERS");
    if (!dev) {
        GTEST_SKIP() << dev.error().message;
    }
    EXPECT_EQ((*dev)->validation_messages(), 0u) << "the loader's notes were counted";
    // A zero-sized buffer breaks VUID-VkBufferCreateInfo-size-00912. Its message is not
    // printed: a validation line in a test's output fails the test (cmake/testing.cmake).
    ink::log::set_level(ink::log::Level::Off);
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    const VkDevice vk = (*dev)->impl().device;
    if (vkCreateBuffer(vk, &info, nullptr, &buffer) == VK_SUCCESS) {
        vkDestroyBuffer(vk, buffer, nullptr);
    }
    ink::log::set_level(ink::log::Level::Info);
    EXPECT_GE((*dev)->validation_messages(), 1u) << "a layer error was not counted";
}

// Issue 13: an injected VK_ERROR_DEVICE_LOST at frame K fails that frame's submit with
// ErrorKind::DeviceLost (exit code 3), every later frame fails at once, and nothing waits: the
// device is torn down within 2 s of the loss.
TEST(DeviceLoss, InjectedLossFailsThatFrameAndEveryLaterOne) {
    const auto before = ink::gpu::Context::process_validation_counts().total();
    DeviceOptions options;
    options.validation = true;
    options.pipeline_cache = "none";
    options.inject_device_lost_at = 3;
    auto dev = ink::gpu::Device::create(options);
    if (!dev) {
        GTEST_SKIP() << dev.error().message;
    }
    ink::gpu::Device& d = **dev;
    for (int frame = 1; frame <= 2; ++frame) {
        ASSERT_TRUE(d.begin_frame());
        ASSERT_TRUE(d.submit_frame()) << "frame " << frame;
    }
    ASSERT_TRUE(d.begin_frame());
    const auto lost_at = std::chrono::steady_clock::now();
    auto submitted = d.submit_frame();
    ASSERT_FALSE(submitted);
    EXPECT_EQ(submitted.error().kind, ink::ErrorKind::DeviceLost);
    EXPECT_EQ(submitted.error().exit_code(), 3);
    EXPECT_NE(submitted.error().message.find("device was lost"), std::string::npos);
    EXPECT_NE(submitted.error().message.find("frame 3"), std::string::npos);
    EXPECT_TRUE(d.lost());
    auto next = d.begin_frame();
    ASSERT_FALSE(next);
    EXPECT_EQ(next.error().kind, ink::ErrorKind::DeviceLost);
    d.wait_idle();
    dev->reset();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - lost_at).count();
    EXPECT_LT(seconds, 2.0);
    EXPECT_EQ(ink::gpu::Context::process_validation_counts().total(), before);
}

} // namespace
