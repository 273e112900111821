#include <ink/core/check.hpp>
#include <ink/gpu/command_list.hpp>
#include <ink/gpu/vulkan/device_impl.hpp>

#include <cstring>

namespace ink::gpu {
namespace {

VkCommandBuffer vk(void* cmd) {
    return static_cast<VkCommandBuffer>(cmd);
}

VkAttachmentLoadOp to_vk(LoadOp op) {
    switch (op) {
    case LoadOp::Clear:
        return VK_ATTACHMENT_LOAD_OP_CLEAR;
    case LoadOp::Load:
        return VK_ATTACHMENT_LOAD_OP_LOAD;
    case LoadOp::DontCare:
        break;
    }
    return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
}

constexpr ImageState SAMPLED{VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                             VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                             VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

} // namespace

void CommandList::reset(void* command_buffer) {
    m_cmd = command_buffer;
    DeviceImpl& d = m_device->impl();
    // All sets bound from the start; see DeviceImpl::default_sets.
    const std::uint32_t zero = 0; // SET_OBJECT's dynamic offset
    vkCmdBindDescriptorSets(vk(m_cmd), VK_PIPELINE_BIND_POINT_GRAPHICS, d.pipeline_layout.get(), 0,
                            SET_COUNT, d.default_sets.data(), 1, &zero);
    m_bound_pipeline = {};
    m_timestamps = 0;
    m_in_pass = false;
    m_stats = {};
}

void CommandList::begin_pass(const PassDesc& pass) {
    INK_CHECK(!m_in_pass, "begin_pass inside a pass");
    DeviceImpl& d = m_device->impl();
    VkCommandBuffer cmd = vk(m_cmd);
    for (ImageId id : pass.reads) {
        d.transition(cmd, d.image(id), SAMPLED);
    }
    VkRenderingAttachmentInfo colors[4]{};
    Extent extent = pass.extent;
    for (std::uint32_t i = 0; i < pass.color_count; ++i) {
        const Attachment& a = pass.colors[i];
        VkRenderingAttachmentInfo& c = colors[i];
        c.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
        if (!a.image.valid()) {
            continue; // an unused slot: the pipeline's format there is Undefined
        }
        ImageSlot& img = d.image(a.image);
        ImageState target{VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                          VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                          VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                              VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT};
        if (a.load != LoadOp::Load) {
            // Old contents are not needed: let the transition discard them.
            img.state.layout = VK_IMAGE_LAYOUT_UNDEFINED;
        }
        d.transition(cmd, img, target);
        c.imageView = img.view;
        c.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        c.loadOp = to_vk(a.load);
        c.storeOp = a.store ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
        if (is_integer(img.desc.format)) {
            std::memcpy(c.clearValue.color.uint32, a.clear_uint.data(), sizeof(std::uint32_t) * 4);
        } else {
            std::memcpy(c.clearValue.color.float32, a.clear_color.data(), sizeof(float) * 4);
        }
        if (extent.width == 0) {
            extent = {img.desc.width, img.desc.height};
        }
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    const bool has_depth = pass.depth.image.valid();
    if (has_depth) {
        ImageSlot& img = d.image(pass.depth.image);
        const VkImageLayout layout = pass.depth_read_only
                                         ? VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL
                                         : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        VkAccessFlags2 access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
        if (!pass.depth_read_only) {
            access |= VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
        }
        if (pass.depth.load != LoadOp::Load) {
            img.state.layout = VK_IMAGE_LAYOUT_UNDEFINED;
        }
        d.transition(cmd, img,
                     {layout,
                      VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                          VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                      access});
        depth.imageView = img.view;
        depth.imageLayout = layout;
        depth.loadOp = to_vk(pass.depth.load);
        depth.storeOp =
            pass.depth.store ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
        depth.clearValue.depthStencil = {pass.depth.clear_depth, 0};
        if (extent.width == 0) {
            extent = {img.desc.width, img.desc.height};
        }
    }
    INK_CHECK(extent.width > 0 && extent.height > 0, "pass without attachments or extent");
    VkRenderingInfo info{VK_STRUCTURE_TYPE_RENDERING_INFO};
    info.renderArea = {{0, 0}, {extent.width, extent.height}};
    info.layerCount = 1;
    info.colorAttachmentCount = pass.color_count;
    info.pColorAttachments = colors;
    info.pDepthAttachment = has_depth ? &depth : nullptr;
    vkCmdBeginRendering(cmd, &info);
    VkViewport viewport{
        0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height),
        0.0f, 1.0f};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    VkRect2D scissor{{0, 0}, {extent.width, extent.height}};
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    m_in_pass = true;
}

void CommandList::end_pass() {
    INK_CHECK(m_in_pass, "end_pass outside a pass");
    vkCmdEndRendering(vk(m_cmd));
    m_in_pass = false;
}

void CommandList::bind_pipeline(PipelineId pipeline) {
    if (pipeline == m_bound_pipeline) {
        return;
    }
    PipelineSlot* p = m_device->impl().pipelines.get(pipeline);
    INK_CHECK(p != nullptr, "stale or invalid PipelineId");
    vkCmdBindPipeline(vk(m_cmd), VK_PIPELINE_BIND_POINT_GRAPHICS, p->pipeline);
    m_bound_pipeline = pipeline;
    ++m_stats.pipeline_binds;
}

void CommandList::bind_set(std::uint32_t slot, DescriptorSetId set, std::uint32_t dynamic_offset) {
    DeviceImpl& d = m_device->impl();
    VkDescriptorSet* s = d.sets.get(set);
    INK_CHECK(s != nullptr, "stale or invalid DescriptorSetId");
    const bool dynamic = slot == SET_OBJECT;
    INK_CHECK(dynamic || dynamic_offset == 0, "only SET_OBJECT takes a dynamic offset");
    vkCmdBindDescriptorSets(vk(m_cmd), VK_PIPELINE_BIND_POINT_GRAPHICS, d.pipeline_layout.get(),
                            slot, 1, s, dynamic ? 1 : 0, dynamic ? &dynamic_offset : nullptr);
    ++m_stats.descriptor_binds;
}

void CommandList::bind_transient_set(std::uint32_t slot, std::span<const SetWrite> writes) {
    DeviceImpl& d = m_device->impl();
    INK_CHECK(slot < d.set_layouts.size(), "descriptor set slot out of range");
    VkDescriptorSetLayout layout = d.set_layouts[slot].get();
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = d.frame().descriptors.get();
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    INK_VK_CHECK(vkAllocateDescriptorSets(d.device, &info, &set));
    ++d.frame().transient_sets;
    write_set(d, set, slot, writes);
    const std::uint32_t zero = 0;
    const bool dynamic = slot == SET_OBJECT;
    vkCmdBindDescriptorSets(vk(m_cmd), VK_PIPELINE_BIND_POINT_GRAPHICS, d.pipeline_layout.get(),
                            slot, 1, &set, dynamic ? 1 : 0, dynamic ? &zero : nullptr);
    ++m_stats.descriptor_binds;
}

void CommandList::push_constants(const void* data, std::uint32_t size, std::uint32_t offset) {
    INK_CHECK(offset + size <= PUSH_CONSTANT_BYTES, "push constants exceed the block");
    vkCmdPushConstants(vk(m_cmd), m_device->impl().pipeline_layout.get(),
                       VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, offset, size,
                       data);
}

void CommandList::bind_vertex_buffer(BufferId buffer, std::uint64_t offset) {
    VkBuffer b = m_device->impl().buffer(buffer).buffer;
    vkCmdBindVertexBuffers(vk(m_cmd), 0, 1, &b, &offset);
}

void CommandList::bind_index_buffer(BufferId buffer, IndexType type, std::uint64_t offset) {
    VkBuffer b = m_device->impl().buffer(buffer).buffer;
    vkCmdBindIndexBuffer(vk(m_cmd), b, offset,
                         type == IndexType::U16 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
}

void CommandList::draw(std::uint32_t vertices, std::uint32_t instances, std::uint32_t first_vertex,
                       std::uint32_t first_instance) {
    vkCmdDraw(vk(m_cmd), vertices, instances, first_vertex, first_instance);
    ++m_stats.draws;
    m_stats.triangles += std::uint64_t{vertices / 3} * instances;
}

void CommandList::draw_indexed(std::uint32_t indices, std::uint32_t instances,
                               std::uint32_t first_index, std::int32_t vertex_offset,
                               std::uint32_t first_instance) {
    vkCmdDrawIndexed(vk(m_cmd), indices, instances, first_index, vertex_offset, first_instance);
    ++m_stats.draws;
    m_stats.triangles += std::uint64_t{indices / 3} * instances;
}

void CommandList::set_scissor(std::int32_t x, std::int32_t y, std::uint32_t width,
                              std::uint32_t height) {
    VkRect2D scissor{{x, y}, {width, height}};
    vkCmdSetScissor(vk(m_cmd), 0, 1, &scissor);
}

std::uint32_t CommandList::write_timestamp() {
    FrameSlot& f = m_device->impl().frame();
    if (!f.queries || m_timestamps >= MAX_TIMESTAMPS) {
        return UINT32_MAX;
    }
    vkCmdWriteTimestamp2(vk(m_cmd), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, f.queries.get(),
                         m_timestamps);
    return m_timestamps++;
}

void CommandList::copy_image_to_buffer(ImageId image, BufferId buffer) {
    INK_CHECK(!m_in_pass, "copy_image_to_buffer inside a pass");
    DeviceImpl& d = m_device->impl();
    VkCommandBuffer cmd = vk(m_cmd);
    ImageSlot& img = d.image(image);
    BufferSlot& buf = d.buffer(buffer);
    const std::uint64_t bytes =
        std::uint64_t{img.desc.width} * img.desc.height * format_bytes(img.desc.format);
    INK_CHECK(buf.desc.size >= bytes, "readback buffer too small for the image");
    d.transition(cmd, img,
                 {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {img.aspect, 0, 0, 1};
    region.imageExtent = {img.desc.width, img.desc.height, 1};
    vkCmdCopyImageToBuffer(cmd, img.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buf.buffer, 1,
                           &region);
    // Make the copy visible to host reads once the frame's fence has signalled.
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void CommandList::prepare_for_sampling(ImageId image) {
    INK_CHECK(!m_in_pass, "prepare_for_sampling inside a pass");
    DeviceImpl& d = m_device->impl();
    d.transition(vk(m_cmd), d.image(image), SAMPLED);
}

} // namespace ink::gpu
