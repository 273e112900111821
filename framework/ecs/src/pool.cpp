#include <ink/ecs/pool.hpp>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <functional>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ink::ecs {

namespace {

constexpr std::array<std::uint32_t, PoolBase::SPARSE_PAGE_SIZE> make_null_page() {
    std::array<std::uint32_t, PoolBase::SPARSE_PAGE_SIZE> page{};
    page.fill(PoolBase::NONE);
    return page;
}

// Shared by every pool for the sparse pages it has not allocated; never written.
constinit std::array<std::uint32_t, PoolBase::SPARSE_PAGE_SIZE> g_null_page = make_null_page();

// Pages a pool allocates one by one before it switches to chunks. First-touch page faults
// dominate filling a large pool (4 KiB faults are expensive, especially in VMs): a chunk the
// kernel backs with 2 MiB pages faults 512 times less. Small pools stay small.
constexpr std::size_t SINGLE_PAGES = 16;
constexpr std::size_t HUGE_PAGE = std::size_t{2} << 20;

std::size_t round_up(std::size_t n, std::size_t to) {
    return (n + to - 1) / to * to;
}

} // namespace

namespace detail {
std::uint32_t next_type_id() {
    static std::atomic<std::uint32_t> next{0};
    return next.fetch_add(1, std::memory_order_relaxed);
}
} // namespace detail

PoolBase::PoolBase(std::size_t value_size, std::size_t value_align)
    : m_block_bytes(
          round_up(VALUE_OFFSET + PAGE_SIZE * value_size, std::max<std::size_t>(value_align, 64))),
      m_page_align(static_cast<std::align_val_t>(std::max<std::size_t>(value_align, 64))) {
    m_sparse.fill(g_null_page.data());
}

PoolBase::~PoolBase() {
    for (std::uint32_t* page : m_sparse) {
        if (page != g_null_page.data()) {
            delete[] page;
        }
    }
    const std::size_t singles = std::min(m_pages.size(), SINGLE_PAGES);
    for (std::size_t i = 0; i < singles; ++i) {
        ::operator delete(m_pages[i], m_page_align);
    }
    for (const auto& chunk : m_chunks) {
        std::free(chunk.first);
    }
}

std::byte* PoolBase::allocate_page() {
    if (m_pages.size() < SINGLE_PAGES) {
        return static_cast<std::byte*>(::operator new(m_block_bytes, m_page_align));
    }
    if (m_chunk_left == 0) {
        // At least 8 blocks per chunk so large components waste under 1/8 of it.
        const std::size_t bytes = round_up(std::max(HUGE_PAGE, 8 * m_block_bytes), HUGE_PAGE);
        void* chunk = std::aligned_alloc(HUGE_PAGE, bytes);
        if (chunk == nullptr) {
            throw std::bad_alloc();
        }
#if defined(MADV_HUGEPAGE)
        (void)madvise(chunk, bytes, MADV_HUGEPAGE); // a hint; fine to be refused
#endif
        m_chunks.emplace_back(static_cast<std::byte*>(chunk), bytes);
        m_chunk_next = static_cast<std::byte*>(chunk);
        m_chunk_left = bytes / m_block_bytes;
    }
    std::byte* block = m_chunk_next;
    m_chunk_next += m_block_bytes;
    --m_chunk_left;
    return block;
}

void PoolBase::set_sparse(std::uint32_t index, std::uint32_t pos) {
    std::uint32_t*& page = m_sparse[index >> SPARSE_PAGE_BITS];
    if (page == g_null_page.data()) {
        if (pos == NONE) {
            return;
        }
        page = new std::uint32_t[SPARSE_PAGE_SIZE];
        std::fill_n(page, SPARSE_PAGE_SIZE, NONE);
    }
    page[index & (SPARSE_PAGE_SIZE - 1)] = pos;
}

std::uint32_t PoolBase::next_position() {
    const std::uint32_t pos = m_size;
    if ((pos >> PAGE_BITS) == m_pages.size()) {
        m_pages.push_back(allocate_page());
    }
    return pos;
}

void PoolBase::push_entity(Entity e, Tick tick) {
    const std::uint32_t pos = m_size++;
    set_dense(pos, e);
    tick_ref(ADDED_OFFSET, pos) = tick;
    tick_ref(CHANGED_OFFSET, pos) = tick;
    set_sparse(e.index(), pos);
}

void PoolBase::move_entry(std::uint32_t from, std::uint32_t to) {
    const Entity e = dense_at(from);
    set_dense(to, e);
    tick_ref(ADDED_OFFSET, to) = tick(ADDED_OFFSET, from);
    tick_ref(CHANGED_OFFSET, to) = tick(CHANGED_OFFSET, from);
    set_sparse(e.index(), to);
}

void PoolBase::swap_entries(std::uint32_t a, std::uint32_t b) {
    const Entity ea = dense_at(a);
    const Entity eb = dense_at(b);
    const Tick added_a = tick(ADDED_OFFSET, a);
    const Tick changed_a = tick(CHANGED_OFFSET, a);
    set_dense(a, eb);
    tick_ref(ADDED_OFFSET, a) = tick(ADDED_OFFSET, b);
    tick_ref(CHANGED_OFFSET, a) = tick(CHANGED_OFFSET, b);
    set_dense(b, ea);
    tick_ref(ADDED_OFFSET, b) = added_a;
    tick_ref(CHANGED_OFFSET, b) = changed_a;
    set_sparse(eb.index(), a);
    set_sparse(ea.index(), b);
}

void PoolBase::arrange(std::span<const Entity> order) {
    INK_CHECK(!locked(), "arrange: not while a view iterates the pool");
    ++m_layout;
    std::uint32_t next = 0;
    for (const Entity e : order) {
        if (!contains(e)) {
            continue;
        }
        const std::uint32_t pos = find(e.index());
        if (pos != next) {
            swap_positions(next, pos);
        }
        ++next;
    }
}

void PoolBase::make_hole(std::uint32_t pos) {
    set_sparse(dense_at(pos).index(), NONE);
    set_dense(pos, NULL_ENTITY);
    m_holes.push_back(pos);
}

std::vector<std::uint32_t> PoolBase::take_holes_descending() {
    std::vector<std::uint32_t> holes = std::move(m_holes);
    m_holes.clear();
    std::sort(holes.begin(), holes.end(), std::greater<>());
    return holes;
}

void PoolBase::unlock() const {
    INK_ASSERT(m_locks > 0);
    if (--m_locks == 0 && !m_holes.empty()) {
        // Views lock through const access too; filling holes is not an observable change.
        const_cast<PoolBase*>(this)->compact();
    }
}

void PoolBase::erase(World& world, Entity e) {
    // Index loop: a hook may register further hooks.
    for (std::size_t i = 0; i < m_on_removed.size(); ++i) {
        m_on_removed[i](world, e);
    }
    if (contains(e)) { // a hook may have removed it already
        remove_entity(e);
    }
}

std::uint32_t PoolBase::aligned_prefix(const PoolBase& other) const {
    Alignment* memo = nullptr;
    for (Alignment& a : m_alignment) {
        if (a.other == &other) {
            memo = &a;
        }
    }
    if (memo == nullptr) {
        memo = &m_alignment[m_alignment_next++ % m_alignment.size()];
        *memo = Alignment{&other, m_layout, other.m_layout, 0};
    } else if (memo->layout != m_layout || memo->other_layout != other.m_layout) {
        *memo = Alignment{&other, m_layout, other.m_layout, 0}; // something moved: re-measure
    }
    // Extend over what was appended since, a page at a time.
    const std::uint32_t limit = std::min(m_size, other.m_size);
    std::uint32_t pos = memo->prefix;
    while (pos < limit) {
        const std::uint32_t page = pos >> PAGE_BITS;
        const std::uint32_t offset = pos & (PAGE_SIZE - 1);
        const std::uint32_t count = std::min(PAGE_SIZE - offset, limit - pos);
        const Entity* mine = entity_page(page) + offset;
        const Entity* theirs = other.entity_page(page) + offset;
        const auto diff = std::mismatch(mine, mine + count, theirs);
        const Entity* hole = std::find_if(mine, diff.first, [](Entity e) { return e.is_null(); });
        pos += static_cast<std::uint32_t>(hole - mine);
        if (hole != mine + count) {
            break;
        }
    }
    memo->prefix = pos;
    return pos;
}

void PoolBase::clamp_ticks(Tick now) {
    for (std::uint32_t pos = 0; pos < m_size; ++pos) {
        for (std::size_t offset : {ADDED_OFFSET, CHANGED_OFFSET}) {
            Tick& t = tick_ref(offset, pos);
            t = clamp_tick_age(t, now);
        }
    }
}

} // namespace ink::ecs
