// Frames in flight: each slot owns a command pool, a fence, a descriptor pool and a query
// pool. begin_frame() waits only for the slot's previous frame (N-2), never for the device.
#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/vulkan/device_impl.hpp>

#include <chrono>
#include <string>

namespace ink::gpu {

Error DeviceImpl::failed(VkResult result, std::string_view what) {
    if (result == VK_ERROR_DEVICE_LOST) {
        lost = true;
    }
    return vk_error(result, what);
}

Result<void> DeviceImpl::wait_fence(VkFence fence, std::string_view what) {
    constexpr std::uint64_t SLICE_NS = 100'000'000;
    const auto start = std::chrono::steady_clock::now();
    for (;;) {
        const VkResult r = vkWaitForFences(device, 1, &fence, VK_TRUE, SLICE_NS);
        if (r == VK_SUCCESS) {
            return {};
        }
        if (r != VK_TIMEOUT) {
            return failed(r, what);
        }
        const double waited =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (waited > GPU_HANG_SECONDS) {
            lost = true;
            return error(ErrorKind::DeviceLost,
                         "the GPU device was lost: " + std::string(what) + " did not finish in " +
                             std::to_string(static_cast<int>(GPU_HANG_SECONDS)) + " s (hung)");
        }
    }
}

Result<void> DeviceImpl::create_frames() {
    for (std::uint32_t i = 0; i < FRAMES_IN_FLIGHT; ++i) {
        FrameSlot& f = frames[i];
        VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pool.queueFamilyIndex = context->queue_family();
        VkCommandPool raw_pool = VK_NULL_HANDLE;
        INK_VK_TRY(vkCreateCommandPool(device, &pool, nullptr, &raw_pool));
        f.pool = OwnedCommandPool(device, raw_pool);
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = raw_pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        INK_VK_TRY(vkAllocateCommandBuffers(device, &alloc, &f.cmd));
        context->set_name(VK_OBJECT_TYPE_COMMAND_BUFFER, f.cmd, "frame " + std::to_string(i));

        VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence raw_fence = VK_NULL_HANDLE;
        INK_VK_TRY(vkCreateFence(device, &fence, nullptr, &raw_fence));
        f.fence = OwnedFence(device, raw_fence);

        const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 64},
                                              {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 64},
                                              {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 16},
                                              {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1024}};
        VkDescriptorPoolCreateInfo dp{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
        dp.maxSets = 256;
        dp.poolSizeCount = 4;
        dp.pPoolSizes = sizes;
        VkDescriptorPool raw_dp = VK_NULL_HANDLE;
        INK_VK_TRY(vkCreateDescriptorPool(device, &dp, nullptr, &raw_dp));
        f.descriptors = OwnedDescriptorPool(device, raw_dp);

        if (context->timestamps_supported()) {
            VkQueryPoolCreateInfo q{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
            q.queryType = VK_QUERY_TYPE_TIMESTAMP;
            q.queryCount = MAX_TIMESTAMPS;
            VkQueryPool raw_q = VK_NULL_HANDLE;
            INK_VK_TRY(vkCreateQueryPool(device, &q, nullptr, &raw_q));
            f.queries = OwnedQueryPool(device, raw_q);
        }
    }
    return {};
}

void DeviceImpl::transition(VkCommandBuffer cmd, ImageSlot& img, const ImageState& to) const {
    const bool same_layout = img.state.layout == to.layout;
    const bool read_after_read =
        same_layout &&
        (img.state.access & ~(VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT)) ==
            0 &&
        (to.access & ~(VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_SHADER_READ_BIT)) == 0;
    if (read_after_read && (img.state.stage & to.stage) == to.stage) {
        return;
    }
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = img.state.stage == VK_PIPELINE_STAGE_2_NONE
                         ? VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT
                         : img.state.stage;
    b.srcAccessMask = img.state.access;
    b.dstStageMask = to.stage;
    b.dstAccessMask = to.access;
    b.oldLayout = img.state.layout;
    b.newLayout = to.layout;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = img.image;
    b.subresourceRange = {img.aspect, 0, VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
    img.state = to;
}

Result<CommandList*> Device::begin_frame() {
    DeviceImpl& d = *m_impl;
    INK_CHECK(!d.recording, "begin_frame while a frame is being recorded");
    if (d.lost) {
        return error(ErrorKind::DeviceLost, "the GPU device was lost; no frame can begin");
    }
    if (d.upload_cmd != VK_NULL_HANDLE) {
        log::debug("gpu", "uploads pending at begin_frame; flushing (load-time work in a frame)");
        INK_TRY(flush_uploads());
    }
    const std::uint64_t serial = d.serials.current() + 1;
    d.current_slot = static_cast<std::uint32_t>(serial % FRAMES_IN_FLIGHT);
    FrameSlot& f = d.frame();
    if (auto waited = d.wait_fence(f.fence.get(), "frame " + std::to_string(f.serial)); !waited) {
        return waited.error();
    }
    d.serials.begin();
    if (f.submitted) {
        d.serials.completed(f.serial);
        if (f.timestamps > 0 && f.queries) {
            std::vector<std::uint64_t> raw(std::size_t{f.timestamps} * 2);
            VkResult r = vkGetQueryPoolResults(
                d.device, f.queries.get(), 0, f.timestamps, raw.size() * sizeof(std::uint64_t),
                raw.data(), 2 * sizeof(std::uint64_t),
                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WITH_AVAILABILITY_BIT);
            bool all = r == VK_SUCCESS;
            CompletedTimestamps done;
            done.serial = f.serial;
            for (std::uint32_t i = 0; i < f.timestamps && all; ++i) {
                all = raw[2 * i + 1] != 0;
                done.ticks.push_back(raw[2 * i]);
            }
            if (all) {
                d.completed_timestamps = std::move(done);
            }
        }
        f.submitted = false;
    }
    d.collect(d.serials.last_completed());

    INK_VK_TRY(vkResetCommandPool(d.device, f.pool.get(), 0));
    INK_VK_TRY(vkResetDescriptorPool(d.device, f.descriptors.get(), 0));
    f.transient_sets = 0;
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    INK_VK_TRY(vkBeginCommandBuffer(f.cmd, &begin));
    if (f.queries) {
        vkCmdResetQueryPool(f.cmd, f.queries.get(), 0, MAX_TIMESTAMPS);
    }
    f.timestamps = 0;
    d.recording = true;
    d.command_list->reset(f.cmd);
    return d.command_list.get();
}

Result<void> Device::submit_frame() {
    DeviceImpl& d = *m_impl;
    INK_CHECK(d.recording, "submit_frame without begin_frame");
    INK_CHECK(!d.command_list->m_in_pass, "submit_frame inside a pass");
    FrameSlot& f = d.frame();
    d.recording = false;
    f.timestamps = d.command_list->m_timestamps;
    INK_VK_TRY(vkEndCommandBuffer(f.cmd));
    if (d.lost || d.serials.current() == d.inject_lost_at) {
        d.submit_waits.clear();
        d.submit_signals.clear();
        const bool injected = !d.lost;
        d.lost = true;
        return error(ErrorKind::DeviceLost,
                     injected ? "the GPU device was lost: vkQueueSubmit2 of frame " +
                                    std::to_string(d.serials.current()) +
                                    " returned VK_ERROR_DEVICE_LOST (injected by "
                                    "INK_INJECT_DEVICE_LOST)"
                              : "the GPU device was lost; no frame can be submitted");
    }
    VkCommandBufferSubmitInfo cmd{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd.commandBuffer = f.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.waitSemaphoreInfoCount = static_cast<std::uint32_t>(d.submit_waits.size());
    submit.pWaitSemaphoreInfos = d.submit_waits.data();
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd;
    submit.signalSemaphoreInfoCount = static_cast<std::uint32_t>(d.submit_signals.size());
    submit.pSignalSemaphoreInfos = d.submit_signals.data();
    VkFence fence = f.fence.get();
    INK_VK_TRY(vkResetFences(d.device, 1, &fence));
    VkResult r = vkQueueSubmit2(d.context->queue(), 1, &submit, fence);
    d.submit_waits.clear();
    d.submit_signals.clear();
    if (r != VK_SUCCESS) {
        return d.failed(r, "vkQueueSubmit2 of frame " + std::to_string(d.serials.current()));
    }
    f.serial = d.serials.current();
    f.submitted = true;
    return {};
}

void Device::abandon_frame() {
    DeviceImpl& d = *m_impl;
    INK_CHECK(d.recording, "abandon_frame without begin_frame");
    if (d.command_list->m_in_pass) {
        d.command_list->end_pass();
    }
    INK_VK_CHECK(vkEndCommandBuffer(d.frame().cmd));
    d.frame().timestamps = 0;
    d.recording = false;
    d.submit_waits.clear();
    d.submit_signals.clear();
}

std::uint64_t Device::frame_serial() const {
    return m_impl->serials.current();
}

std::uint32_t Device::frame_slot() const {
    return m_impl->current_slot;
}

std::optional<CompletedTimestamps> Device::take_completed_timestamps() {
    return std::exchange(m_impl->completed_timestamps, std::nullopt);
}

bool Device::frame_completed(std::uint64_t serial) const {
    return m_impl->serials.last_completed() >= serial;
}

CommandList* Device::current_commands() {
    return m_impl->recording ? m_impl->command_list.get() : nullptr;
}

bool Device::lost() const {
    return m_impl->lost;
}

void Device::wait_idle() {
    DeviceImpl& d = *m_impl;
    // Also when lost: an injected loss leaves the real device running earlier frames; a real
    // one makes this return VK_ERROR_DEVICE_LOST at once.
    if (const VkResult r = vkDeviceWaitIdle(d.device); r == VK_ERROR_DEVICE_LOST) {
        d.lost = true;
        return;
    } else if (r != VK_SUCCESS) {
        vk_fatal(r, "vkDeviceWaitIdle", __FILE__, __LINE__);
    }
    for (FrameSlot& f : d.frames) {
        if (f.submitted) {
            d.serials.completed(f.serial);
        }
    }
    d.collect(d.serials.last_completed());
}

} // namespace ink::gpu
