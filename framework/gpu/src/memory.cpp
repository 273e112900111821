#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/gpu/vulkan/memory.hpp>

#include <algorithm>

namespace ink::gpu {

DeviceAllocator::DeviceAllocator(VkPhysicalDevice physical, VkDevice device,
                                 std::uint64_t block_size)
    : m_device(device), m_block_size(block_size) {
    vkGetPhysicalDeviceMemoryProperties(physical, &m_props);
    VkPhysicalDeviceProperties props{};
    vkGetPhysicalDeviceProperties(physical, &props);
    // Buffers and optimal-tiling images may share a block; aligning every range to the
    // granularity keeps them on separate pages without tracking resource kinds.
    m_granularity = std::max<std::uint64_t>(1, props.limits.bufferImageGranularity);
    m_atom = std::max<std::uint64_t>(1, props.limits.nonCoherentAtomSize);
}

DeviceAllocator::~DeviceAllocator() {
    for (std::uint32_t i = 0; i < m_blocks.size(); ++i) {
        if (m_blocks[i].memory != VK_NULL_HANDLE) {
            if (m_blocks[i].ranges->allocation_count() != 0) {
                log::warn("gpu", "allocator: block {} destroyed with {} live allocations", i,
                          m_blocks[i].ranges->allocation_count());
            }
            release_block(i);
        }
    }
}

std::optional<std::uint32_t> DeviceAllocator::find_type(std::uint32_t type_bits,
                                                        VkMemoryPropertyFlags required,
                                                        VkMemoryPropertyFlags preferred) const {
    std::optional<std::uint32_t> fallback;
    for (std::uint32_t i = 0; i < m_props.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags flags = m_props.memoryTypes[i].propertyFlags;
        if ((type_bits & (1u << i)) == 0 || (flags & required) != required) {
            continue;
        }
        if ((flags & preferred) == preferred) {
            return i;
        }
        if (!fallback) {
            fallback = i;
        }
    }
    return fallback;
}

Result<std::uint32_t> DeviceAllocator::new_block(std::uint32_t type, std::uint64_t size,
                                                 bool dedicated) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    INK_VK_TRY(vkAllocateMemory(m_device, &info, nullptr, &memory));
    ++m_device_allocations_total;
    Block block;
    block.memory = memory;
    block.memory_type = type;
    block.dedicated = dedicated;
    block.ranges = std::make_unique<RangeAllocator>(size);
    if ((m_props.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0) {
        if (VkResult r = vkMapMemory(m_device, memory, 0, VK_WHOLE_SIZE, 0, &block.mapped);
            r != VK_SUCCESS) {
            vkFreeMemory(m_device, memory, nullptr);
            return vk_error(r, "vkMapMemory");
        }
    }
    for (std::uint32_t i = 0; i < m_blocks.size(); ++i) {
        if (m_blocks[i].memory == VK_NULL_HANDLE) {
            m_blocks[i] = std::move(block);
            return i;
        }
    }
    m_blocks.push_back(std::move(block));
    return static_cast<std::uint32_t>(m_blocks.size() - 1);
}

void DeviceAllocator::release_block(std::uint32_t index) {
    Block& block = m_blocks[index];
    if (block.mapped != nullptr) {
        vkUnmapMemory(m_device, block.memory);
    }
    vkFreeMemory(m_device, block.memory, nullptr);
    block = Block{};
}

Result<Allocation> DeviceAllocator::allocate(const VkMemoryRequirements& requirements,
                                             VkMemoryPropertyFlags required,
                                             VkMemoryPropertyFlags preferred) {
    auto type = find_type(requirements.memoryTypeBits, required, preferred | required);
    if (!type) {
        return error(ErrorKind::Unsupported, "no Vulkan memory type with the required properties");
    }
    const bool host_visible =
        (m_props.memoryTypes[*type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
    const bool coherent =
        (m_props.memoryTypes[*type].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
    std::uint64_t alignment = std::max<std::uint64_t>(requirements.alignment, m_granularity);
    if (host_visible && !coherent) {
        alignment = std::max(alignment, m_atom);
    }
    std::uint64_t size = (requirements.size + alignment - 1) & ~(alignment - 1);

    std::optional<std::uint32_t> block_index;
    std::optional<std::uint64_t> offset;
    if (size <= m_block_size / 2) {
        for (std::uint32_t i = 0; i < m_blocks.size() && !offset; ++i) {
            Block& b = m_blocks[i];
            if (b.memory != VK_NULL_HANDLE && !b.dedicated && b.memory_type == *type) {
                offset = b.ranges->allocate(size, alignment);
                block_index = i;
            }
        }
        if (!offset) {
            auto made = new_block(*type, m_block_size, false);
            if (!made) {
                return made.error();
            }
            block_index = *made;
            offset = m_blocks[*block_index].ranges->allocate(size, alignment);
        }
    } else {
        auto made = new_block(*type, size, true);
        if (!made) {
            return made.error();
        }
        block_index = *made;
        offset = m_blocks[*block_index].ranges->allocate(size, alignment);
    }
    INK_CHECK(offset.has_value(), "fresh memory block cannot hold its first allocation");
    const Block& b = m_blocks[*block_index];
    Allocation a;
    a.memory = b.memory;
    a.offset = *offset;
    a.size = size;
    a.block = *block_index;
    a.memory_type = *type;
    a.coherent = coherent;
    a.mapped = b.mapped != nullptr ? static_cast<char*>(b.mapped) + *offset : nullptr;
    return a;
}

void DeviceAllocator::free(const Allocation& allocation) {
    if (!allocation.valid()) {
        return;
    }
    INK_CHECK(allocation.block < m_blocks.size() &&
                  m_blocks[allocation.block].memory == allocation.memory,
              "free of an allocation from another allocator");
    Block& block = m_blocks[allocation.block];
    block.ranges->free(allocation.offset);
    if (block.ranges->allocation_count() != 0) {
        return;
    }
    if (block.dedicated) {
        release_block(allocation.block);
        return;
    }
    // Keep one empty shared block per memory type so alternating create/destroy does not
    // thrash vkAllocateMemory; release any further empty ones.
    for (std::uint32_t i = 0; i < m_blocks.size(); ++i) {
        const Block& other = m_blocks[i];
        if (i != allocation.block && other.memory != VK_NULL_HANDLE && !other.dedicated &&
            other.memory_type == block.memory_type && other.ranges->allocation_count() == 0) {
            release_block(allocation.block);
            return;
        }
    }
}

void DeviceAllocator::flush(const Allocation& allocation, std::uint64_t offset,
                            std::uint64_t size) const {
    if (allocation.coherent || !allocation.valid()) {
        return;
    }
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = allocation.memory;
    const std::uint64_t begin = (allocation.offset + offset) & ~(m_atom - 1);
    const std::uint64_t end =
        std::min(allocation.offset + allocation.size,
                 (allocation.offset + offset + size + m_atom - 1) & ~(m_atom - 1));
    range.offset = begin;
    range.size = end - begin;
    INK_VK_CHECK(vkFlushMappedMemoryRanges(m_device, 1, &range));
}

void DeviceAllocator::invalidate(const Allocation& allocation) const {
    if (allocation.coherent || !allocation.valid()) {
        return;
    }
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = allocation.memory;
    range.offset = allocation.offset;
    range.size = allocation.size;
    INK_VK_CHECK(vkInvalidateMappedMemoryRanges(m_device, 1, &range));
}

AllocatorStats DeviceAllocator::stats() const {
    AllocatorStats s;
    for (const Block& b : m_blocks) {
        if (b.memory == VK_NULL_HANDLE) {
            continue;
        }
        ++s.blocks;
        s.block_bytes += b.ranges->capacity();
        s.used_bytes += b.ranges->used();
        s.allocations += b.ranges->allocation_count();
    }
    s.device_allocations_total = m_device_allocations_total;
    return s;
}

} // namespace ink::gpu
