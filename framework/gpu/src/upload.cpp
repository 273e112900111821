// Load-time staging uploads: copies are batched into one command buffer and submitted by
// flush_uploads(), which waits (setup time, never inside the frame loop).
#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/vulkan/device_impl.hpp>

#include <algorithm>
#include <cstring>

namespace ink::gpu {

Result<VkCommandBuffer> DeviceImpl::upload_commands() {
    if (upload_cmd != VK_NULL_HANDLE) {
        return upload_cmd;
    }
    if (!upload_pool) {
        VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        pool.queueFamilyIndex = context->queue_family();
        VkCommandPool raw = VK_NULL_HANDLE;
        INK_VK_TRY(vkCreateCommandPool(device, &pool, nullptr, &raw));
        upload_pool = OwnedCommandPool(device, raw);
        VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VkFence raw_fence = VK_NULL_HANDLE;
        INK_VK_TRY(vkCreateFence(device, &fence, nullptr, &raw_fence));
        upload_fence = OwnedFence(device, raw_fence);
    }
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = upload_pool.get();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    INK_VK_TRY(vkAllocateCommandBuffers(device, &alloc, &upload_cmd));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    INK_VK_TRY(vkBeginCommandBuffer(upload_cmd, &begin));
    return upload_cmd;
}

namespace {

Result<BufferSlot*> make_staging(Device& device, DeviceImpl& d, std::span<const std::byte> bytes) {
    auto id =
        device.create_buffer({bytes.size(), BUFFER_TRANSFER_SRC, MemoryUsage::Upload, "staging"});
    if (!id) {
        return id.error();
    }
    // The staging buffer leaves the pool: it lives in the upload batch until the flush.
    auto slot = d.buffers.take(*id);
    std::memcpy(slot->memory.mapped, bytes.data(), bytes.size());
    d.allocator->flush(slot->memory, 0, bytes.size());
    d.upload_staging.push_back(std::move(*slot));
    return &d.upload_staging.back();
}

} // namespace

Result<void> Device::write_buffer(BufferId buffer, std::span<const std::byte> bytes,
                                  std::uint64_t offset) {
    DeviceImpl& d = *m_impl;
    BufferSlot& b = d.buffer(buffer);
    INK_CHECK(offset + bytes.size() <= b.desc.size, "write_buffer past the end of the buffer");
    if (bytes.empty()) {
        return {};
    }
    if (b.memory.mapped != nullptr) {
        std::memcpy(static_cast<char*>(b.memory.mapped) + offset, bytes.data(), bytes.size());
        d.allocator->flush(b.memory, offset, bytes.size());
        return {};
    }
    auto cmd = d.upload_commands();
    if (!cmd) {
        return cmd.error();
    }
    const VkBuffer dst = b.buffer; // take the handle before staging may grow the pool
    auto staging = make_staging(*this, d, bytes);
    if (!staging) {
        return staging.error();
    }
    VkBufferCopy copy{0, offset, bytes.size()};
    vkCmdCopyBuffer(*cmd, (*staging)->buffer, dst, 1, &copy);
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(*cmd, &dep);
    return {};
}

namespace {

void subresource_barrier(VkCommandBuffer cmd, VkImage image, std::uint32_t mip, std::uint32_t layer,
                         VkImageLayout from, VkImageLayout to, VkAccessFlags2 src_access,
                         VkAccessFlags2 dst_access) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    b.srcAccessMask = src_access;
    b.dstStageMask = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    b.dstAccessMask = dst_access;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 1, layer, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace

Result<void> Device::write_image(ImageId image, std::span<const std::byte> texels,
                                 std::uint32_t layer, std::uint32_t mip, bool generate_mips) {
    DeviceImpl& d = *m_impl;
    ImageSlot* img = &d.image(image);
    INK_CHECK(layer < img->desc.layers && mip < img->desc.mips, "write_image out of range");
    const std::uint32_t w = std::max(1u, img->desc.width >> mip);
    const std::uint32_t h = std::max(1u, img->desc.height >> mip);
    INK_CHECK(texels.size() == std::uint64_t{w} * h * format_bytes(img->desc.format),
              "write_image: texel data does not match the mip size");
    auto cmd = d.upload_commands();
    if (!cmd) {
        return cmd.error();
    }
    auto staging = make_staging(*this, d, texels);
    if (!staging) {
        return staging.error();
    }
    img = &d.image(image);
    // The whole image rests in TRANSFER_DST between uploads; flush_uploads() makes it
    // sampleable.
    d.transition(*cmd, *img,
                 {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT});
    VkBufferImageCopy copy{};
    copy.imageSubresource = {img->aspect, mip, layer, 1};
    copy.imageExtent = {w, h, 1};
    vkCmdCopyBufferToImage(*cmd, (*staging)->buffer, img->image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
    if (generate_mips) {
        for (std::uint32_t m = mip + 1; m < img->desc.mips; ++m) {
            subresource_barrier(*cmd, img->image, m - 1, layer,
                                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            VkImageBlit blit{};
            blit.srcSubresource = {img->aspect, m - 1, layer, 1};
            blit.srcOffsets[1] = {
                static_cast<std::int32_t>(std::max(1u, img->desc.width >> (m - 1))),
                static_cast<std::int32_t>(std::max(1u, img->desc.height >> (m - 1))), 1};
            blit.dstSubresource = {img->aspect, m, layer, 1};
            blit.dstOffsets[1] = {static_cast<std::int32_t>(std::max(1u, img->desc.width >> m)),
                                  static_cast<std::int32_t>(std::max(1u, img->desc.height >> m)),
                                  1};
            vkCmdBlitImage(*cmd, img->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, img->image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
            subresource_barrier(*cmd, img->image, m - 1, layer,
                                VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_ACCESS_2_TRANSFER_READ_BIT,
                                VK_ACCESS_2_TRANSFER_WRITE_BIT);
        }
    }
    if (std::find(d.upload_images.begin(), d.upload_images.end(), image) == d.upload_images.end()) {
        d.upload_images.push_back(image);
    }
    return {};
}

Result<void> Device::flush_uploads() {
    DeviceImpl& d = *m_impl;
    if (d.upload_cmd == VK_NULL_HANDLE) {
        return {};
    }
    for (ImageId id : d.upload_images) {
        if (ImageSlot* img = d.images.get(id);
            img != nullptr && (img->desc.usage & IMAGE_SAMPLED)) {
            d.transition(d.upload_cmd, *img,
                         {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                          VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
        }
    }
    d.upload_images.clear();
    INK_VK_TRY(vkEndCommandBuffer(d.upload_cmd));
    VkCommandBufferSubmitInfo cmd_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd_info.commandBuffer = d.upload_cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmd_info;
    VkFence fence = d.upload_fence.get();
    INK_VK_TRY(vkResetFences(d.device, 1, &fence));
    if (VkResult r = vkQueueSubmit2(d.context->queue(), 1, &submit, fence); r != VK_SUCCESS) {
        return d.failed(r, "vkQueueSubmit2 (uploads)");
    }
    INK_TRY(d.wait_fence(fence, "the uploads"));
    vkFreeCommandBuffers(d.device, d.upload_pool.get(), 1, &d.upload_cmd);
    d.upload_cmd = VK_NULL_HANDLE;
    for (BufferSlot& b : d.upload_staging) {
        d.destroy_now(b);
    }
    d.upload_staging.clear();
    return {};
}

} // namespace ink::gpu
