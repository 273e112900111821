// Device creation, resources and descriptor sets. Frames live in frames.cpp, pipelines in
// pipelines.cpp, uploads in upload.cpp.
#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/vulkan/device_impl.hpp>

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>

namespace ink::gpu {

VkFormat to_vk(Format format) {
    switch (format) {
    case Format::Undefined:
        return VK_FORMAT_UNDEFINED;
    case Format::R8Unorm:
        return VK_FORMAT_R8_UNORM;
    case Format::RGBA8Unorm:
        return VK_FORMAT_R8G8B8A8_UNORM;
    case Format::RGBA8Srgb:
        return VK_FORMAT_R8G8B8A8_SRGB;
    case Format::BGRA8Unorm:
        return VK_FORMAT_B8G8R8A8_UNORM;
    case Format::BGRA8Srgb:
        return VK_FORMAT_B8G8R8A8_SRGB;
    case Format::RGBA16Float:
        return VK_FORMAT_R16G16B16A16_SFLOAT;
    case Format::R32Uint:
        return VK_FORMAT_R32_UINT;
    case Format::RG32Uint:
        return VK_FORMAT_R32G32_UINT;
    case Format::D32Float:
        return VK_FORMAT_D32_SFLOAT;
    }
    return VK_FORMAT_UNDEFINED;
}

Format from_vk(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R8_UNORM:
        return Format::R8Unorm;
    case VK_FORMAT_R8G8B8A8_UNORM:
        return Format::RGBA8Unorm;
    case VK_FORMAT_R8G8B8A8_SRGB:
        return Format::RGBA8Srgb;
    case VK_FORMAT_B8G8R8A8_UNORM:
        return Format::BGRA8Unorm;
    case VK_FORMAT_B8G8R8A8_SRGB:
        return Format::BGRA8Srgb;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return Format::RGBA16Float;
    case VK_FORMAT_R32_UINT:
        return Format::R32Uint;
    case VK_FORMAT_R32G32_UINT:
        return Format::RG32Uint;
    case VK_FORMAT_D32_SFLOAT:
        return Format::D32Float;
    default:
        return Format::Undefined;
    }
}

BufferSlot& DeviceImpl::buffer(BufferId id) {
    BufferSlot* slot = buffers.get(id);
    INK_CHECK(slot != nullptr, "stale or invalid BufferId");
    return *slot;
}

ImageSlot& DeviceImpl::image(ImageId id) {
    ImageSlot* slot = images.get(id);
    INK_CHECK(slot != nullptr, "stale or invalid ImageId");
    return *slot;
}

void DeviceImpl::destroy_now(BufferSlot& slot) {
    if (slot.buffer != VK_NULL_HANDLE) {
        vkDestroyBuffer(device, slot.buffer, nullptr);
    }
    allocator->free(slot.memory);
    slot = BufferSlot{};
}

void DeviceImpl::destroy_now(ImageSlot& slot) {
    if (slot.view != VK_NULL_HANDLE) {
        vkDestroyImageView(device, slot.view, nullptr);
    }
    if (!slot.external && slot.image != VK_NULL_HANDLE) {
        vkDestroyImage(device, slot.image, nullptr);
    }
    allocator->free(slot.memory);
    slot = ImageSlot{};
}

void DeviceImpl::collect(std::uint64_t completed) {
    retired_buffers.collect(completed, [&](BufferSlot& b) { destroy_now(b); });
    retired_images.collect(completed, [&](ImageSlot& i) { destroy_now(i); });
    retired_sets.collect(completed, [&](VkDescriptorSet& s) {
        vkFreeDescriptorSets(device, persistent_pool.get(), 1, &s);
    });
}

Result<void> DeviceImpl::create_layouts() {
    const VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    auto make = [&](std::span<const VkDescriptorType> types,
                    OwnedDescriptorSetLayout& out) -> Result<void> {
        std::vector<VkDescriptorSetLayoutBinding> bindings;
        for (std::uint32_t i = 0; i < types.size(); ++i) {
            bindings.push_back({i, types[i], 1, stages, nullptr});
        }
        VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        info.bindingCount = static_cast<std::uint32_t>(bindings.size());
        info.pBindings = bindings.data();
        VkDescriptorSetLayout layout = VK_NULL_HANDLE;
        INK_VK_TRY(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout));
        out = OwnedDescriptorSetLayout(device, layout);
        return {};
    };
    const VkDescriptorType sampler = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    const VkDescriptorType frame_types[] = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                            VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, sampler, sampler};
    const VkDescriptorType material_types[] = {sampler};
    const VkDescriptorType pass_types[] = {sampler, sampler, sampler, sampler};
    const VkDescriptorType object_types[] = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC};
    INK_TRY(make(frame_types, set_layouts[SET_FRAME]));
    INK_TRY(make(material_types, set_layouts[SET_MATERIAL]));
    INK_TRY(make(pass_types, set_layouts[SET_PASS]));
    INK_TRY(make(object_types, set_layouts[SET_OBJECT]));

    std::array<VkDescriptorSetLayout, SET_COUNT> raw{};
    for (std::uint32_t i = 0; i < SET_COUNT; ++i) {
        raw[i] = set_layouts[i].get();
    }
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                             PUSH_CONSTANT_BYTES};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = SET_COUNT;
    info.pSetLayouts = raw.data();
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    INK_VK_TRY(vkCreatePipelineLayout(device, &info, nullptr, &layout));
    pipeline_layout = OwnedPipelineLayout(device, layout);

    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 256},
                                          {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 256},
                                          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 256},
                                          {sampler, 8192}};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pool.maxSets = 4096;
    pool.poolSizeCount = 4;
    pool.pPoolSizes = sizes;
    VkDescriptorPool raw_pool = VK_NULL_HANDLE;
    INK_VK_TRY(vkCreateDescriptorPool(device, &pool, nullptr, &raw_pool));
    persistent_pool = OwnedDescriptorPool(device, raw_pool);
    return {};
}

Device::Device() : m_impl(std::make_unique<DeviceImpl>()) {}

Result<std::unique_ptr<Device>> Device::create(const DeviceOptions& options) {
    ContextOptions ctx;
    ctx.validation = options.validation;
    ctx.device = options.device;
    auto context = Context::create(ctx);
    if (!context) {
        return context.error();
    }
    return create(std::move(*context), options);
}

Result<std::unique_ptr<Device>> Device::create(std::unique_ptr<Context> context,
                                               const DeviceOptions& options) {
    std::unique_ptr<Device> dev(new Device());
    DeviceImpl& d = *dev->m_impl;
    d.context = std::move(context);
    d.device = d.context->device();
    d.allocator = std::make_unique<DeviceAllocator>(d.context->physical(), d.device);
    d.command_list.reset(new CommandList(*dev));
    INK_TRY(d.create_layouts());
    INK_TRY(d.create_frames());
    INK_TRY(d.create_defaults(*dev));
    d.pipeline_cache_path = options.pipeline_cache;
    d.inject_lost_at = options.inject_device_lost_at;
    if (const char* env = std::getenv("INK_INJECT_DEVICE_LOST");
        env != nullptr && d.inject_lost_at == 0) {
        d.inject_lost_at = std::strtoull(env, nullptr, 10);
    }
    d.load_pipeline_cache();
    return dev;
}

Device::~Device() {
    DeviceImpl& d = *m_impl;
    if (d.device == VK_NULL_HANDLE) {
        return;
    }
    vkDeviceWaitIdle(d.device);
    d.save_pipeline_cache();
    d.collect(UINT64_MAX);
    for (BufferSlot& b : d.upload_staging) {
        d.destroy_now(b);
    }
    d.buffers.for_each([&](BufferSlot& b) { d.destroy_now(b); });
    d.images.for_each([&](ImageSlot& i) { d.destroy_now(i); });
    d.pipelines.for_each(
        [&](PipelineSlot& p) { vkDestroyPipeline(d.device, p.pipeline, nullptr); });
    d.samplers = {};
    d.shader_modules.clear();
    d.pipeline_cache.reset();
    d.frames = {};
    d.upload_fence.reset();
    d.upload_pool.reset();
    d.persistent_pool.reset();
    d.pipeline_layout.reset();
    for (auto& l : d.set_layouts) {
        l.reset();
    }
    d.allocator.reset();
    d.context.reset();
}

Context& Device::context() {
    return *m_impl->context;
}

DeviceInfo Device::info() const {
    const Context& c = *m_impl->context;
    DeviceInfo i;
    i.name = c.device_name();
    i.driver = c.driver_info();
    i.api_version = c.api_version_string();
    i.cpu = c.is_cpu_device();
    i.timestamps = c.timestamps_supported();
    i.timestamp_period_ns = c.timestamp_period();
    i.timestamp_valid_bits = c.timestamp_valid_bits();
    return i;
}

std::uint32_t Device::validation_messages() const {
    return m_impl->context->validation_counts().total();
}

bool Device::validation_enabled() const {
    return m_impl->context->validation_enabled();
}

LiveObjects Device::live_objects() const {
    const DeviceImpl& d = *m_impl;
    const AllocatorStats memory = d.allocator->stats();
    LiveObjects live;
    live.memory_allocations = memory.blocks;
    live.memory_bytes = memory.block_bytes;
    live.buffers = static_cast<std::uint32_t>(d.buffers.live());
    live.images = static_cast<std::uint32_t>(d.images.live());
    live.descriptor_sets = static_cast<std::uint32_t>(d.sets.live() + d.retired_sets.size());
    for (const FrameSlot& f : d.frames) {
        live.descriptor_sets += f.transient_sets;
    }
    live.retired = static_cast<std::uint32_t>(d.retired_buffers.size() + d.retired_images.size() +
                                              d.retired_sets.size());
    return live;
}

Result<BufferId> Device::create_buffer(const BufferDesc& desc) {
    DeviceImpl& d = *m_impl;
    INK_CHECK(desc.size > 0, "buffer size must be positive");
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = desc.size;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (desc.usage & BUFFER_VERTEX) {
        info.usage |= VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    }
    if (desc.usage & BUFFER_INDEX) {
        info.usage |= VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
    }
    if (desc.usage & BUFFER_UNIFORM) {
        info.usage |= VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    }
    if (desc.usage & BUFFER_STORAGE) {
        info.usage |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    }
    if (desc.usage & BUFFER_TRANSFER_SRC) {
        info.usage |= VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    }
    if ((desc.usage & BUFFER_TRANSFER_DST) || desc.memory == MemoryUsage::GpuOnly) {
        info.usage |= VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    }
    BufferSlot slot;
    slot.desc = desc;
    INK_VK_TRY(vkCreateBuffer(d.device, &info, nullptr, &slot.buffer));
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(d.device, slot.buffer, &req);
    VkMemoryPropertyFlags required = 0;
    VkMemoryPropertyFlags preferred = 0;
    switch (desc.memory) {
    case MemoryUsage::GpuOnly:
        preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        break;
    case MemoryUsage::Upload:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        break;
    case MemoryUsage::Readback:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        break;
    }
    auto memory = d.allocator->allocate(req, required, preferred);
    if (!memory) {
        vkDestroyBuffer(d.device, slot.buffer, nullptr);
        return memory.error();
    }
    slot.memory = *memory;
    INK_VK_TRY(vkBindBufferMemory(d.device, slot.buffer, slot.memory.memory, slot.memory.offset));
    d.context->set_name(VK_OBJECT_TYPE_BUFFER, slot.buffer, desc.name);
    return d.buffers.add(std::move(slot));
}

void* Device::mapped(BufferId buffer) {
    BufferSlot& b = m_impl->buffer(buffer);
    return b.desc.memory == MemoryUsage::GpuOnly ? nullptr : b.memory.mapped;
}

void Device::invalidate(BufferId buffer) {
    m_impl->allocator->invalidate(m_impl->buffer(buffer).memory);
}

std::uint64_t Device::buffer_size(BufferId buffer) const {
    return m_impl->buffer(buffer).desc.size;
}

Result<ImageId> Device::create_image(const ImageDesc& desc) {
    DeviceImpl& d = *m_impl;
    INK_CHECK(desc.width > 0 && desc.height > 0 && desc.layers > 0, "image size must be positive");
    ImageSlot slot;
    slot.desc = desc;
    if (slot.desc.mips == 0) {
        slot.desc.mips = std::bit_width(std::max(desc.width, desc.height));
    }
    const bool depth = is_depth(desc.format);
    slot.aspect = depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;

    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = to_vk(desc.format);
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = slot.desc.mips;
    info.arrayLayers = desc.layers;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (desc.usage & IMAGE_SAMPLED) {
        info.usage |= VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    }
    if (desc.usage & IMAGE_COLOR_ATTACHMENT) {
        info.usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    }
    if (desc.usage & IMAGE_DEPTH_ATTACHMENT) {
        info.usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    }
    if (desc.usage & IMAGE_TRANSFER_SRC) {
        info.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    }
    if (desc.usage & IMAGE_TRANSFER_DST) {
        info.usage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    }
    if (slot.desc.mips > 1) {
        info.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    }
    INK_VK_TRY(vkCreateImage(d.device, &info, nullptr, &slot.image));
    VkMemoryRequirements req{};
    vkGetImageMemoryRequirements(d.device, slot.image, &req);
    auto memory = d.allocator->allocate(req, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!memory) {
        vkDestroyImage(d.device, slot.image, nullptr);
        return memory.error();
    }
    slot.memory = *memory;
    INK_VK_TRY(vkBindImageMemory(d.device, slot.image, slot.memory.memory, slot.memory.offset));

    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = slot.image;
    view.viewType = desc.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    view.format = info.format;
    view.subresourceRange = {slot.aspect, 0, slot.desc.mips, 0, desc.layers};
    if (VkResult r = vkCreateImageView(d.device, &view, nullptr, &slot.view); r != VK_SUCCESS) {
        d.destroy_now(slot);
        return vk_error(r, "vkCreateImageView");
    }
    d.context->set_name(VK_OBJECT_TYPE_IMAGE, slot.image, desc.name);
    return d.images.add(std::move(slot));
}

Result<ImageId> DeviceImpl::add_external_image(VkImage img, VkFormat format, Extent extent,
                                               const std::string& name) {
    ImageSlot slot;
    slot.image = img;
    slot.external = true;
    slot.desc.width = extent.width;
    slot.desc.height = extent.height;
    slot.desc.format = from_vk(format);
    slot.desc.usage = IMAGE_COLOR_ATTACHMENT | IMAGE_TRANSFER_SRC;
    slot.desc.name = name;
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = img;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    INK_VK_TRY(vkCreateImageView(device, &view, nullptr, &slot.view));
    context->set_name(VK_OBJECT_TYPE_IMAGE, img, name);
    return images.add(std::move(slot));
}

void DeviceImpl::remove_external_image(ImageId id) {
    if (auto slot = images.take(id)) {
        destroy_now(*slot);
    }
}

Extent Device::image_extent(ImageId image) const {
    const ImageSlot& i = m_impl->image(image);
    return {i.desc.width, i.desc.height};
}

Format Device::image_format(ImageId image) const {
    return m_impl->image(image).desc.format;
}

Result<SamplerId> Device::create_sampler(const SamplerDesc& desc) {
    DeviceImpl& d = *m_impl;
    for (const auto& [known, id] : d.sampler_cache) {
        if (known == desc) {
            return id;
        }
    }
    auto filter = [](SamplerDesc::Filter f) {
        return f == SamplerDesc::Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
    };
    auto wrap = [](SamplerDesc::Wrap w) {
        switch (w) {
        case SamplerDesc::Wrap::ClampToEdge:
            return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case SamplerDesc::Wrap::MirroredRepeat:
            return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        case SamplerDesc::Wrap::Repeat:
            break;
        }
        return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    };
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = filter(desc.mag);
    info.minFilter = filter(desc.min);
    info.mipmapMode = desc.mip == SamplerDesc::Filter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                                                               : VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = wrap(desc.wrap_u);
    info.addressModeV = wrap(desc.wrap_v);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.maxLod = VK_LOD_CLAMP_NONE;
    VkPhysicalDeviceFeatures features{};
    vkGetPhysicalDeviceFeatures(d.context->physical(), &features);
    // lavapipe filters anisotropically in software, over 100x slower than trilinear (a
    // textured 640x360 frame took minutes): CPU devices get trilinear filtering.
    if (desc.max_anisotropy > 1.0f && features.samplerAnisotropy == VK_TRUE &&
        !d.context->is_cpu_device()) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy =
            std::min(desc.max_anisotropy, d.context->properties().limits.maxSamplerAnisotropy);
    }
    VkSampler sampler = VK_NULL_HANDLE;
    INK_VK_TRY(vkCreateSampler(d.device, &info, nullptr, &sampler));
    SamplerId id = d.samplers.add(OwnedSampler(d.device, sampler));
    d.sampler_cache.emplace_back(desc, id);
    return id;
}

namespace {

constexpr std::uint32_t SET_BINDINGS[SET_COUNT] = {4, 1, 4, 1};

VkDescriptorType buffer_type(std::uint32_t slot, std::uint32_t binding) {
    if (slot == SET_OBJECT) {
        return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC;
    }
    return slot == SET_FRAME && binding == 0 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                             : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

void fill_writes(DeviceImpl& d, VkDescriptorSet set, std::span<const SetWrite> given,
                 std::vector<VkWriteDescriptorSet>& out, std::vector<VkDescriptorBufferInfo>& bufs,
                 std::vector<VkDescriptorImageInfo>& imgs, std::uint32_t slot) {
    std::vector<SetWrite> writes(given.begin(), given.end());
    for (std::uint32_t b = 0; b < SET_BINDINGS[slot]; ++b) {
        const bool present = std::any_of(writes.begin(), writes.end(),
                                         [&](const SetWrite& w) { return w.binding == b; });
        if (present) {
            continue;
        }
        SetWrite w;
        w.binding = b;
        if ((slot == SET_FRAME && b == 0) || slot == SET_OBJECT) {
            w.buffer = d.dummy_uniform;
        } else if (slot == SET_FRAME && b == 1) {
            w.buffer = d.dummy_storage;
        } else {
            w.image = d.dummy_image;
            w.sampler = d.dummy_sampler;
        }
        writes.push_back(w);
    }
    bufs.reserve(writes.size());
    imgs.reserve(writes.size());
    for (const SetWrite& w : writes) {
        INK_CHECK(w.binding < SET_BINDINGS[slot], "descriptor binding out of range");
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = set;
        write.dstBinding = w.binding;
        write.descriptorCount = 1;
        if (w.buffer.valid()) {
            BufferSlot& b = d.buffer(w.buffer);
            bufs.push_back({b.buffer, w.offset, w.range == 0 ? VK_WHOLE_SIZE : w.range});
            write.descriptorType = buffer_type(slot, w.binding);
            write.pBufferInfo = &bufs.back();
        } else {
            ImageSlot& i = d.image(w.image);
            OwnedSampler* s = d.samplers.get(w.sampler);
            INK_CHECK(s != nullptr, "stale or invalid SamplerId");
            imgs.push_back({s->get(), i.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
            write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
            write.pImageInfo = &imgs.back();
        }
        out.push_back(write);
    }
}

} // namespace

void write_set(DeviceImpl& d, VkDescriptorSet set, std::uint32_t slot,
               std::span<const SetWrite> writes) {
    std::vector<VkWriteDescriptorSet> out;
    std::vector<VkDescriptorBufferInfo> bufs;
    std::vector<VkDescriptorImageInfo> imgs;
    fill_writes(d, set, writes, out, bufs, imgs, slot);
    vkUpdateDescriptorSets(d.device, static_cast<std::uint32_t>(out.size()), out.data(), 0,
                           nullptr);
}

Result<DescriptorSetId> Device::create_set(std::uint32_t slot, std::span<const SetWrite> writes) {
    DeviceImpl& d = *m_impl;
    INK_CHECK(slot < d.set_layouts.size(), "descriptor set slot out of range");
    VkDescriptorSetLayout layout = d.set_layouts[slot].get();
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = d.persistent_pool.get();
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    INK_VK_TRY(vkAllocateDescriptorSets(d.device, &info, &set));
    write_set(d, set, slot, writes);
    return d.sets.add(set);
}

void Device::destroy(BufferId buffer) {
    DeviceImpl& d = *m_impl;
    if (auto slot = d.buffers.take(buffer)) {
        d.retired_buffers.push(d.serials.current(), std::move(*slot));
    }
}

void Device::destroy(ImageId image) {
    DeviceImpl& d = *m_impl;
    if (auto slot = d.images.take(image)) {
        d.retired_images.push(d.serials.current(), std::move(*slot));
    }
}

void Device::destroy(DescriptorSetId set) {
    DeviceImpl& d = *m_impl;
    if (auto slot = d.sets.take(set)) {
        d.retired_sets.push(d.serials.current(), *slot);
    }
}

Result<void> DeviceImpl::create_defaults(Device& dev) {
    // Big enough for any uniform block a shader declares (SET_OBJECT's is 336 bytes).
    auto ub = dev.create_buffer(
        {DUMMY_UNIFORM_BYTES, BUFFER_UNIFORM, MemoryUsage::Upload, "dummy uniform"});
    auto sb = dev.create_buffer({256, BUFFER_STORAGE, MemoryUsage::Upload, "dummy storage"});
    auto img = dev.create_image({1, 1, 1, 1, Format::RGBA8Unorm, IMAGE_SAMPLED, "dummy image"});
    auto sampler = dev.create_sampler({});
    if (!ub || !sb || !img || !sampler) {
        return error(ErrorKind::Gpu, "cannot create default descriptor resources");
    }
    dummy_uniform = *ub;
    dummy_storage = *sb;
    dummy_image = *img;
    dummy_sampler = *sampler;
    std::memset(dev.mapped(dummy_uniform), 0, DUMMY_UNIFORM_BYTES);
    std::memset(dev.mapped(dummy_storage), 0, 256);
    const std::byte white[4] = {std::byte{255}, std::byte{255}, std::byte{255}, std::byte{255}};
    INK_TRY(dev.write_image(dummy_image, white));
    INK_TRY(dev.flush_uploads());
    for (std::uint32_t s = 0; s < SET_COUNT; ++s) {
        auto set = dev.create_set(s, {});
        if (!set) {
            return set.error();
        }
        default_sets[s] = *sets.get(*set);
    }
    return {};
}

std::uint32_t Device::uniform_offset_alignment() const {
    return static_cast<std::uint32_t>(
        m_impl->context->properties().limits.minUniformBufferOffsetAlignment);
}

std::uint64_t Device::pipelines_created() const {
    return m_impl->pipelines_created;
}

} // namespace ink::gpu
