#pragma once
// Component storage: one sparse set per component type. A paged sparse array maps an entity
// index to a position in the packed arrays (entities, ticks, values) that views walk. The packed
// arrays live in fixed pages of PAGE_SIZE positions, one allocation per page holding all three,
// so nothing moves when a pool grows: references stay valid and growth never copies.

#include <ink/core/check.hpp>
#include <ink/ecs/entity.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <new>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace ink::ecs {

class World;

/// A hook run when a component is added (after) or removed (before) on an entity.
using ComponentHook = std::function<void(World&, Entity)>;

/// What every component pool shares: the entity set, ticks, hooks and locking.
class PoolBase {
  public:
    static constexpr std::uint32_t NONE = 0xffffffffu; ///< "no position" in the sparse array
    static constexpr std::uint32_t SPARSE_PAGE_BITS = 12;
    static constexpr std::uint32_t SPARSE_PAGE_SIZE = 1u << SPARSE_PAGE_BITS;
    static constexpr std::uint32_t SPARSE_PAGES = (Entity::INDEX_MASK + 1) / SPARSE_PAGE_SIZE;
    static constexpr std::uint32_t PAGE_BITS = 10;
    static constexpr std::uint32_t PAGE_SIZE = 1u << PAGE_BITS; ///< packed positions per page

    virtual ~PoolBase();
    PoolBase(const PoolBase&) = delete;
    PoolBase& operator=(const PoolBase&) = delete;

    /// Position of the component of the entity with this index, or NONE. Branch-free: absent
    /// pages point at a shared page of NONEs.
    [[nodiscard]] std::uint32_t find(std::uint32_t index) const {
        return m_sparse[index >> SPARSE_PAGE_BITS][index & (SPARSE_PAGE_SIZE - 1)];
    }
    /// Whether this exact entity (index and version) has the component.
    [[nodiscard]] bool contains(Entity e) const {
        const std::uint32_t pos = find(e.index());
        return pos != NONE && dense_at(pos) == e;
    }
    /// Number of components held.
    [[nodiscard]] std::size_t size() const { return m_size - m_holes.size(); }
    /// Whether the pool holds no component.
    [[nodiscard]] bool empty() const { return size() == 0; }
    /// Length of the packed arrays, including holes left by removals during iteration.
    [[nodiscard]] std::size_t dense_size() const { return m_size; }
    /// Entity at a packed position (NULL_ENTITY for a hole).
    [[nodiscard]] Entity dense_at(std::size_t pos) const {
        return entity_page(pos >> PAGE_BITS)[pos & (PAGE_SIZE - 1)];
    }
    /// The PAGE_SIZE entities of packed page `page` (positions page * PAGE_SIZE ...).
    [[nodiscard]] const Entity* entity_page(std::size_t page) const {
        return reinterpret_cast<const Entity*>(m_pages[page] + ENTITY_OFFSET);
    }
    /// Tick at which the component at `pos` was added.
    [[nodiscard]] Tick added_at(std::size_t pos) const { return tick(ADDED_OFFSET, pos); }
    /// Tick at which the component at `pos` was last added, replaced, patched or written.
    [[nodiscard]] Tick changed_at(std::size_t pos) const { return tick(CHANGED_OFFSET, pos); }
    /// The PAGE_SIZE changed ticks of packed page `page` (views stamp a page at a time).
    [[nodiscard]] Tick* changed_page(std::size_t page) {
        return reinterpret_cast<Tick*>(m_pages[page] + CHANGED_OFFSET);
    }
    /// Stamps the component at `pos` as changed at `tick`.
    void mark_changed_at(std::size_t pos, Tick tick) { tick_ref(CHANGED_OFFSET, pos) = tick; }

    /// Removes the component of a live entity that has it, running the removal hooks first.
    void erase(World& world, Entity e);
    /// Removes the component of `e` (present) without hooks: swap-and-pop, or a hole if locked.
    virtual void remove_entity(Entity e) = 0;
    /// Removes every component without running hooks (the world is being torn down).
    virtual void clear_silently() = 0;
    /// Reorders the packed arrays so the listed entities that have the component come first,
    /// in list order (the others follow in unspecified order). Moves components, so earlier
    /// references to them are invalid afterwards. INK_CHECK while a view iterates the pool.
    void arrange(std::span<const Entity> order);

    /// While locked (a view is iterating), removals leave holes instead of moving elements.
    void lock() const { ++m_locks; }
    /// Releases one lock; the last one fills the holes.
    void unlock() const;
    /// Whether some view is iterating this pool.
    [[nodiscard]] bool locked() const { return m_locks != 0; }
    /// Bumped by every removal and every compaction: packed positions cached by a system
    /// (e.g. transform propagation) are still right while this is unchanged.
    [[nodiscard]] std::uint32_t layout_version() const { return m_layout; }

    /// Number of leading packed positions at which this pool and `other` hold the same
    /// entities (no holes), so a view can index both directly instead of through the sparse
    /// array. Memoised per pool pair until either pool's layout changes; appends extend it.
    [[nodiscard]] std::uint32_t aligned_prefix(const PoolBase& other) const;

    /// Hooks run after a component is added to an entity.
    std::vector<ComponentHook>& on_added() { return m_on_added; }
    /// Hooks run before a component is removed from an entity (also when it is destroyed).
    std::vector<ComponentHook>& on_removed() { return m_on_removed; }
    /// Whether any removal hook is registered.
    [[nodiscard]] bool has_remove_hooks() const { return !m_on_removed.empty(); }

    /// Clamps ticks older than MAX_TICK_AGE to now - MAX_TICK_AGE (see World::check_change_ticks).
    void clamp_ticks(Tick now);

  protected:
    // Page layout: PAGE_SIZE entities, added ticks, changed ticks, then PAGE_SIZE values.
    static constexpr std::size_t ENTITY_OFFSET = 0;
    static constexpr std::size_t ADDED_OFFSET = PAGE_SIZE * sizeof(Entity);
    static constexpr std::size_t CHANGED_OFFSET = ADDED_OFFSET + PAGE_SIZE * sizeof(Tick);
    static constexpr std::size_t VALUE_OFFSET = CHANGED_OFFSET + PAGE_SIZE * sizeof(Tick);

    PoolBase(std::size_t value_size, std::size_t value_align);

    /// Start of the value slot at `pos`, for values of `size` bytes (the derived pool passes
    /// sizeof(T), a constant the compiler folds).
    [[nodiscard]] std::byte* value_slot(std::size_t pos, std::size_t size) const {
        return m_pages[pos >> PAGE_BITS] + VALUE_OFFSET + (pos & (PAGE_SIZE - 1)) * size;
    }
    /// Reserves the next packed position (allocating a page when needed); not yet recorded.
    std::uint32_t next_position();
    /// Records `e` at the position next_position() returned.
    void push_entity(Entity e, Tick tick);
    /// Moves the bookkeeping of `from` to `to` (a hole or a removed element).
    void move_entry(std::uint32_t from, std::uint32_t to);
    /// Exchanges the bookkeeping (entity, ticks, sparse entries) of two positions.
    void swap_entries(std::uint32_t a, std::uint32_t b);
    /// Forgets the entity at `pos` and records a hole there (locked removal).
    void make_hole(std::uint32_t pos);
    /// Fills holes after the last unlock; only the component type knows how to move values.
    virtual void compact() = 0;
    /// Exchanges two packed positions (values, entities, ticks, sparse entries).
    virtual void swap_positions(std::uint32_t a, std::uint32_t b) = 0;
    /// Positions of holes in descending order (consumed by compact()).
    std::vector<std::uint32_t> take_holes_descending();
    void set_sparse(std::uint32_t index, std::uint32_t pos);
    void set_dense(std::size_t pos, Entity e) {
        reinterpret_cast<Entity*>(m_pages[pos >> PAGE_BITS] +
                                  ENTITY_OFFSET)[pos & (PAGE_SIZE - 1)] = e;
    }

    std::uint32_t m_size = 0;   ///< packed length, holes included
    std::uint32_t m_layout = 0; ///< see layout_version()

  private:
    [[nodiscard]] Tick tick(std::size_t offset, std::size_t pos) const {
        return reinterpret_cast<const Tick*>(m_pages[pos >> PAGE_BITS] +
                                             offset)[pos & (PAGE_SIZE - 1)];
    }
    [[nodiscard]] Tick& tick_ref(std::size_t offset, std::size_t pos) {
        return reinterpret_cast<Tick*>(m_pages[pos >> PAGE_BITS] + offset)[pos & (PAGE_SIZE - 1)];
    }

    /// Allocates the block of the next page: individually while the pool is small, then
    /// carved from 2 MiB-aligned chunks the kernel may back with huge pages.
    std::byte* allocate_page();

    std::array<std::uint32_t*, SPARSE_PAGES> m_sparse;
    std::vector<std::byte*> m_pages;
    std::vector<std::pair<std::byte*, std::size_t>> m_chunks; ///< owned chunks (start, bytes)
    std::byte* m_chunk_next = nullptr; ///< next free block in the newest chunk
    std::size_t m_chunk_left = 0;      ///< blocks left there
    std::vector<std::uint32_t> m_holes;
    std::vector<ComponentHook> m_on_added;
    std::vector<ComponentHook> m_on_removed;
    struct Alignment {
        const PoolBase* other = nullptr;
        std::uint32_t layout = 0;       ///< this pool's layout version it was measured at
        std::uint32_t other_layout = 0; ///< the other pool's
        std::uint32_t prefix = 0;
    };
    mutable std::array<Alignment, 4> m_alignment{}; ///< small memo, replaced round-robin
    mutable std::uint32_t m_alignment_next = 0;
    std::size_t m_block_bytes; ///< one page: entities, ticks, values
    std::align_val_t m_page_align;
    mutable std::uint32_t m_locks = 0;
};

/// Storage of one component type T (any move-constructible type).
template <class T>
class Pool final : public PoolBase {
    static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "components are plain types");
    static_assert(std::is_move_constructible_v<T> && std::is_destructible_v<T>,
                  "components must be movable");
    static_assert(alignof(T) <= 4096, "component alignment above 4096");

  public:
    Pool() : PoolBase(sizeof(T), alignof(T)) {}
    ~Pool() override { clear_silently(); }

    /// Component at a packed position.
    [[nodiscard]] T& at(std::size_t pos) { return *std::launder(reinterpret_cast<T*>(slot(pos))); }
    /// Component at a packed position.
    [[nodiscard]] const T& at(std::size_t pos) const {
        return *std::launder(reinterpret_cast<const T*>(slot(pos)));
    }
    /// Component of `e`, or nullptr when absent or `e` is stale.
    [[nodiscard]] T* try_get(Entity e) {
        const std::uint32_t pos = find(e.index());
        return pos != NONE && dense_at(pos) == e ? &at(pos) : nullptr;
    }
    /// Component of `e`, or nullptr when absent or `e` is stale.
    [[nodiscard]] const T* try_get(Entity e) const {
        const std::uint32_t pos = find(e.index());
        return pos != NONE && dense_at(pos) == e ? &at(pos) : nullptr;
    }

    /// Constructs T for `e` (which must not have one) at the end of the packed arrays.
    template <class... A>
    T& construct(Entity e, Tick tick, A&&... args) {
        const std::uint32_t pos = next_position();
        T* value = ::new (static_cast<void*>(slot(pos))) T(make(std::forward<A>(args)...));
        push_entity(e, tick); // after construction: a throwing constructor leaves no trace
        return *value;
    }

    /// Replaces the value at `pos` with a T built from `args`.
    template <class... A>
    T& replace_at(std::uint32_t pos, A&&... args) {
        T fresh = make(std::forward<A>(args)...);
        std::destroy_at(&at(pos));
        return *::new (static_cast<void*>(slot(pos))) T(std::move(fresh));
    }

    /// Removes the component of `e` (present) without hooks: swap-and-pop, or a hole if locked.
    void remove_entity(Entity e) override {
        const std::uint32_t pos = find(e.index());
        INK_ASSERT(pos != NONE && dense_at(pos) == e);
        ++m_layout;
        std::destroy_at(&at(pos));
        if (locked()) {
            make_hole(pos);
            return;
        }
        fill_from_last(pos);
        set_sparse(e.index(), NONE);
    }

    void clear_silently() override {
        for (std::uint32_t pos = 0; pos < m_size; ++pos) {
            const Entity e = dense_at(pos);
            if (!e.is_null()) {
                set_sparse(e.index(), NONE);
                std::destroy_at(&at(pos));
            }
        }
        m_size = 0;
        ++m_layout;
        (void)take_holes_descending();
    }

  private:
    [[nodiscard]] std::byte* slot(std::size_t pos) const { return value_slot(pos, sizeof(T)); }

    template <class... A>
    static T make(A&&... args) {
        if constexpr (std::is_constructible_v<T, A&&...>) {
            return T(std::forward<A>(args)...);
        } else {
            return T{std::forward<A>(args)...};
        }
    }

    // Moves the last element into the empty slot `pos` (unless it is the last) and pops it.
    void fill_from_last(std::uint32_t pos) {
        const std::uint32_t last = m_size - 1;
        if (pos != last) {
            ::new (static_cast<void*>(slot(pos))) T(std::move(at(last)));
            std::destroy_at(&at(last));
            move_entry(last, pos);
        }
        --m_size;
    }

    void swap_positions(std::uint32_t a, std::uint32_t b) override {
        T held(std::move(at(a)));
        std::destroy_at(&at(a));
        ::new (static_cast<void*>(slot(a))) T(std::move(at(b)));
        std::destroy_at(&at(b));
        ::new (static_cast<void*>(slot(b))) T(std::move(held));
        swap_entries(a, b);
    }

    void compact() override {
        ++m_layout;
        for (std::uint32_t hole : take_holes_descending()) {
            fill_from_last(hole);
        }
    }
};

} // namespace ink::ecs
