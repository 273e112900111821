#pragma once
// Device memory sub-allocation: large blocks per memory type, carved by RangeAllocator.
// Debian 12 packages no VMA; this is the small allocator Inkwell needs (load-time resources,
// no per-frame allocation), not a general one.

#include <ink/gpu/range_allocator.hpp>
#include <ink/gpu/vulkan/vk.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace ink::gpu {

/// One sub-allocation: a range of a VkDeviceMemory block.
struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    std::uint64_t offset = 0;
    std::uint64_t size = 0;
    void* mapped = nullptr; ///< host pointer to `offset` when the memory is host-visible
    std::uint32_t block = UINT32_MAX;
    std::uint32_t memory_type = 0;
    bool coherent = true;
    [[nodiscard]] bool valid() const { return memory != VK_NULL_HANDLE; }
};

/// Counters for reports and tests.
struct AllocatorStats {
    std::uint32_t blocks = 0;                   ///< live VkDeviceMemory objects
    std::uint64_t block_bytes = 0;              ///< bytes in those blocks
    std::uint64_t used_bytes = 0;               ///< bytes handed out
    std::uint64_t allocations = 0;              ///< live sub-allocations
    std::uint64_t device_allocations_total = 0; ///< vkAllocateMemory calls so far
};

/// Sub-allocates device memory from blocks of `block_size` bytes (64 MiB by default); a request
/// larger than half a block gets a block of its own.
class DeviceAllocator {
  public:
    DeviceAllocator(VkPhysicalDevice physical, VkDevice device,
                    std::uint64_t block_size = 64ull << 20);
    DeviceAllocator(const DeviceAllocator&) = delete;
    DeviceAllocator& operator=(const DeviceAllocator&) = delete;
    ~DeviceAllocator();

    /// Memory meeting `requirements` with all `required` property flags, preferring `preferred`.
    Result<Allocation> allocate(const VkMemoryRequirements& requirements,
                                VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred);
    /// Returns an allocation; frees its block when it becomes empty (dedicated blocks at once,
    /// shared blocks are kept one at a time for reuse).
    void free(const Allocation& allocation);

    /// Flushes a host write when the memory is not coherent.
    void flush(const Allocation& allocation, std::uint64_t offset, std::uint64_t size) const;
    /// Invalidates before a host read when the memory is not coherent.
    void invalidate(const Allocation& allocation) const;

    [[nodiscard]] AllocatorStats stats() const;
    [[nodiscard]] std::uint64_t block_size() const { return m_block_size; }

  private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        std::uint32_t memory_type = 0;
        void* mapped = nullptr;
        bool dedicated = false;
        std::unique_ptr<RangeAllocator> ranges;
    };
    std::optional<std::uint32_t> find_type(std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                           VkMemoryPropertyFlags preferred) const;
    Result<std::uint32_t> new_block(std::uint32_t type, std::uint64_t size, bool dedicated);
    void release_block(std::uint32_t index);

    VkDevice m_device;
    VkPhysicalDeviceMemoryProperties m_props{};
    std::uint64_t m_block_size;
    std::uint64_t m_granularity = 1;
    std::uint64_t m_atom = 1;
    std::vector<Block> m_blocks;
    std::uint64_t m_device_allocations_total = 0;
};

} // namespace ink::gpu
