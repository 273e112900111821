#include <ink/core/check.hpp>
#include <ink/gpu/range_allocator.hpp>

namespace ink::gpu {

RangeAllocator::RangeAllocator(std::uint64_t capacity) : m_capacity(capacity) {
    if (capacity > 0) {
        m_free.emplace(0, capacity);
    }
}

std::optional<std::uint64_t> RangeAllocator::allocate(std::uint64_t size, std::uint64_t alignment) {
    INK_CHECK(alignment != 0 && (alignment & (alignment - 1)) == 0,
              "alignment must be a power of two");
    if (size == 0) {
        size = 1;
    }
    for (auto it = m_free.begin(); it != m_free.end(); ++it) {
        const std::uint64_t begin = it->first;
        const std::uint64_t length = it->second;
        const std::uint64_t aligned = (begin + alignment - 1) & ~(alignment - 1);
        if (aligned < begin || aligned - begin > length || length - (aligned - begin) < size) {
            continue;
        }
        const std::uint64_t end = aligned + size;
        m_free.erase(it);
        // The padding before `aligned` stays with the allocation so free() can give it back
        // whole; the tail after `end` goes back to the free list.
        if (end < begin + length) {
            m_free.emplace(end, begin + length - end);
        }
        m_allocated.emplace(aligned, Live{begin, end - begin});
        m_used += end - begin;
        return aligned;
    }
    return std::nullopt;
}

void RangeAllocator::free(std::uint64_t offset) {
    auto it = m_allocated.find(offset);
    INK_CHECK(it != m_allocated.end(), "free of an offset this allocator did not hand out");
    const Live live = it->second;
    m_allocated.erase(it);
    m_used -= live.size;
    insert_free(live.begin, live.size);
}

void RangeAllocator::insert_free(std::uint64_t begin, std::uint64_t size) {
    auto next = m_free.lower_bound(begin);
    if (next != m_free.end() && begin + size == next->first) {
        size += next->second;
        next = m_free.erase(next);
    }
    if (next != m_free.begin()) {
        auto prev = std::prev(next);
        if (prev->first + prev->second == begin) {
            prev->second += size;
            return;
        }
    }
    m_free.emplace(begin, size);
}

} // namespace ink::gpu
