#pragma once
// Offset allocator for one memory block: first fit over an ordered free list with coalescing.
// Pure bookkeeping (no Vulkan), so it is unit-tested on its own.

#include <cstdint>
#include <map>
#include <optional>

namespace ink::gpu {

/// Hands out aligned [offset, offset + size) ranges of a block of `capacity` bytes.
class RangeAllocator {
  public:
    /// A block of `capacity` bytes, all free.
    explicit RangeAllocator(std::uint64_t capacity);

    /// An aligned range of `size` bytes (alignment: a power of two), or nothing when no free
    /// range fits. Size 0 is treated as 1.
    std::optional<std::uint64_t> allocate(std::uint64_t size, std::uint64_t alignment);

    /// Returns a range given out by allocate(); INK_CHECK on an unknown offset.
    void free(std::uint64_t offset);

    /// Total capacity in bytes.
    [[nodiscard]] std::uint64_t capacity() const { return m_capacity; }
    /// Bytes currently handed out (including alignment padding kept with a range).
    [[nodiscard]] std::uint64_t used() const { return m_used; }
    /// Number of live ranges.
    [[nodiscard]] std::size_t allocation_count() const { return m_allocated.size(); }
    /// Number of separate free ranges (1 when nothing is allocated).
    [[nodiscard]] std::size_t free_range_count() const { return m_free.size(); }

  private:
    struct Live {
        std::uint64_t begin; ///< start of the range including its alignment padding
        std::uint64_t size;  ///< padded size
    };
    void insert_free(std::uint64_t begin, std::uint64_t size);

    std::uint64_t m_capacity;
    std::uint64_t m_used = 0;
    std::map<std::uint64_t, std::uint64_t> m_free; ///< begin -> size, never adjacent
    std::map<std::uint64_t, Live> m_allocated;     ///< aligned offset -> padded range
};

} // namespace ink::gpu
