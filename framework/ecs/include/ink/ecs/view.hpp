#pragma once
// Views: iterate the entities that have every listed component, pass the exclusions and the
// change filters. Iteration walks the smallest listed pool and looks the others up by index.
//
// Iteration rules (docs/ecs.md): the pools of the listed components are locked while each()
// runs. Removing components or destroying entities (the current one or others) is allowed:
// the change is immediate (has() is false at once), a removed entity not yet reached is not
// visited, and every other entity is visited exactly once. Adding is allowed too and never
// moves existing components; an entity that starts matching during the iteration is visited
// at most once and only if it still matches when reached (never when its component of the
// driving pool was added during the iteration). Holes left by removals are filled when the
// outermost iteration ends. A non-const listed type marks that component Changed for every
// entity visited; list it as `const T` for read-only access.
//
// Where the listed pools hold the same entities at the same packed positions (entities given
// the same components in the same order, the usual case), iteration indexes them directly,
// like EnTT's groups but without declaring one; elsewhere it looks entities up by index.

#include <ink/ecs/entity.hpp>
#include <ink/ecs/pool.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>

namespace ink::ecs {

/// View filter: skip entities that have any of X.
template <class... X>
struct exclude_t {};
/// View filter value: `world.view<A>(ecs::exclude<B, C>)`.
template <class... X>
inline constexpr exclude_t<X...> exclude{};

/// View filter: entities whose T was changed (ADDED false: added, replaced, patched or written
/// through a non-const view) or added (ADDED true) after `since` (default: the running
/// system's last run, see World::run_system). Spelt changed_t / added_t.
template <class T, bool ADDED>
struct tick_filter_t {
    Tick since = 0;              ///< used when explicit_since
    bool explicit_since = false; ///< false: the running system's last-run tick
};
/// Changed filter type: `world.view<const T>(ecs::changed<T>)`.
template <class T>
using changed_t = tick_filter_t<T, false>;
/// Added filter type: `world.view<const T>(ecs::added<T>)`.
template <class T>
using added_t = tick_filter_t<T, true>;

/// View filter value: `world.view<const T>(ecs::changed<T>)`.
template <class T>
inline constexpr changed_t<T> changed{};
/// Changed filter with an explicit tick (for code that keeps its own last-run tick).
template <class T>
constexpr changed_t<T> changed_since(Tick since) {
    return changed_t<T>{since, true};
}
/// View filter value: `world.view<const T>(ecs::added<T>)`.
template <class T>
inline constexpr added_t<T> added{};
/// Added filter with an explicit tick.
template <class T>
constexpr added_t<T> added_since(Tick since) {
    return added_t<T>{since, true};
}

namespace detail {

/// A change filter resolved to its pool.
struct TickFilter {
    const PoolBase* pool = nullptr;
    Tick since = 0;
    bool explicit_since = false;
    bool added = false;
};

template <class F>
struct FilterTraits {
    static constexpr bool VALID = false;
};
template <class... X>
struct FilterTraits<exclude_t<X...>> {
    static constexpr bool VALID = true;
    static constexpr std::size_t EXCLUDES = sizeof...(X);
    static constexpr std::size_t TICKS = 0;
};
template <class T, bool ADDED>
struct FilterTraits<tick_filter_t<T, ADDED>> {
    static constexpr bool VALID = true;
    static constexpr std::size_t EXCLUDES = 0;
    static constexpr std::size_t TICKS = 1;
};

template <class T>
using PoolPtr =
    std::conditional_t<std::is_const_v<T>, const Pool<std::remove_const_t<T>>*, Pool<T>*>;

template <class U, class... T>
constexpr std::size_t index_of() {
    constexpr bool same[] = {std::is_same_v<std::remove_const_t<U>, std::remove_const_t<T>>...};
    for (std::size_t i = 0; i < sizeof...(T); ++i) {
        if (same[i]) {
            return i;
        }
    }
    return sizeof...(T);
}

template <class... T>
constexpr bool unique_types() {
    constexpr std::size_t count = sizeof...(T);
    constexpr std::size_t first[] = {index_of<T, T...>()...};
    for (std::size_t i = 0; i < count; ++i) {
        if (first[i] != i) {
            return false;
        }
    }
    return true;
}

} // namespace detail

/// Entities with every T (const T: read-only), none of NX excluded types, passing NF change
/// filters. Made by World::view; cheap to build, meant to be used where it is made.
template <std::size_t NX, std::size_t NF, class... T>
class View {
    static_assert(sizeof...(T) > 0, "a view lists at least one component");
    static_assert(detail::unique_types<T...>(), "a view lists each component once");
    static constexpr std::size_t N = sizeof...(T);

  public:
    /// Built by World::view.
    View(std::tuple<detail::PoolPtr<T>...> pools, std::array<const PoolBase*, NX> excluded,
         std::array<detail::TickFilter, NF> filters, const Tick* now, const Tick* last_run)
        : m_pools(pools), m_excluded(excluded), m_filters(filters), m_now(now),
          m_last_run(last_run) {}

    /// Calls f(Entity, T&...) or f(T&...) for every match, in the driving pool's order.
    template <class F>
    void each(F&& f) const {
        if (!ready()) {
            return;
        }
        const Locks locks(m_pools);
        dispatch<0, true>(smallest(), f);
    }

    /// Upper bound on the number of matches: the size of the smallest listed pool.
    [[nodiscard]] std::size_t size_hint() const { return ready() ? std::get<0>(pool_sizes()) : 0; }

    /// Number of matches (walks the view; marks nothing Changed).
    [[nodiscard]] std::size_t count() const {
        std::size_t n = 0;
        if (ready()) {
            auto counter = [&n](Entity, const T&...) { ++n; };
            const Locks locks(m_pools);
            dispatch<0, false>(smallest(), counter);
        }
        return n;
    }

    /// Whether `e` matches the view now.
    [[nodiscard]] bool contains(Entity e) const {
        if (!ready()) {
            return false;
        }
        const bool all = std::apply([e](auto*... p) { return (p->contains(e) && ...); }, m_pools);
        return all && !excluded(e.index()) && passes(e.index(), *m_now);
    }

    /// The U component of a matching entity.
    template <class U>
    [[nodiscard]] decltype(auto) get(Entity e) const {
        constexpr std::size_t k = detail::index_of<U, T...>();
        static_assert(k < N, "get<U>: U is not listed in the view");
        auto* pool = std::get<k>(m_pools);
        const std::uint32_t pos = pool->find(e.index());
        INK_CHECK(pos != PoolBase::NONE && pool->dense_at(pos) == e,
                  "View::get: entity does not have the component");
        return pool->at(pos);
    }

  private:
    struct Locks {
        explicit Locks(const std::tuple<detail::PoolPtr<T>...>& pools) : m_pools(pools) {
            std::apply([](auto*... p) { (p->lock(), ...); }, m_pools);
        }
        ~Locks() {
            std::apply([](auto*... p) { (p->unlock(), ...); }, m_pools);
        }
        Locks(const Locks&) = delete;
        Locks& operator=(const Locks&) = delete;
        const std::tuple<detail::PoolPtr<T>...>& m_pools;
    };

    [[nodiscard]] bool ready() const {
        const bool pools = std::apply([](auto*... p) { return ((p != nullptr) && ...); }, m_pools);
        for (const auto& f : m_filters) {
            if (f.pool == nullptr) {
                return false;
            }
        }
        return pools;
    }

    /// (smallest size, its position in T...)
    [[nodiscard]] std::pair<std::size_t, std::size_t> pool_sizes() const {
        std::pair<std::size_t, std::size_t> best{std::numeric_limits<std::size_t>::max(), 0};
        std::size_t k = 0;
        std::apply(
            [&](auto*... p) {
                ((p->dense_size() < best.first ? (best = {p->dense_size(), k}) : best, ++k), ...);
            },
            m_pools);
        return best;
    }
    [[nodiscard]] std::size_t smallest() const { return pool_sizes().second; }

    [[nodiscard]] bool excluded(std::uint32_t index) const {
        for (const PoolBase* x : m_excluded) {
            if (x != nullptr && x->find(index) != PoolBase::NONE) {
                return true;
            }
        }
        return false;
    }

    [[nodiscard]] bool passes(std::uint32_t index, Tick now) const {
        for (const auto& f : m_filters) {
            const std::uint32_t pos = f.pool->find(index);
            if (pos == PoolBase::NONE) {
                return false;
            }
            const Tick tick = f.added ? f.pool->added_at(pos) : f.pool->changed_at(pos);
            if (!tick_is_newer(tick, f.explicit_since ? f.since : *m_last_run, now)) {
                return false;
            }
        }
        return true;
    }

    template <std::size_t D, bool MARK, class F>
    void dispatch(std::size_t driver, F& f) const {
        if constexpr (D + 1 < N) {
            if (driver != D) {
                dispatch<D + 1, MARK>(driver, f);
                return;
            }
        }
        run<D, MARK>(f, std::index_sequence_for<T...>{});
    }

    // Positions of entity `index` in the other pools; false when one lacks it. Entities in the
    // driving pool are alive, so the index alone identifies them in the other pools.
    template <std::size_t D, std::size_t... K>
    [[nodiscard]] bool gather(std::uint32_t index, std::uint32_t i,
                              std::array<std::uint32_t, N>& pos, std::index_sequence<K...>) const {
        const auto one = [&]<std::size_t J>(std::integral_constant<std::size_t, J>) {
            if constexpr (J == D) {
                pos[J] = i;
                return true;
            } else {
                pos[J] = std::get<J>(m_pools)->find(index);
                return pos[J] != PoolBase::NONE;
            }
        };
        return (one(std::integral_constant<std::size_t, K>{}) && ...);
    }

    template <std::size_t D, bool MARK, class F, std::size_t... K>
    void run(F& f, std::index_sequence<K...> seq) const {
        const std::size_t n = std::get<D>(m_pools)->dense_size(); // later appends not visited
        std::size_t begin = 0;
        if constexpr (N > 1) {
            begin = run_aligned<D, MARK>(f, n, seq);
        }
        run_sparse<D, MARK>(f, begin, n, seq);
    }

    // Fast path over the leading positions where every listed pool holds the same entity: no
    // sparse lookups. Stops (returning where) as soon as f removes anything from a listed pool,
    // which would leave holes or (after the iteration) move elements.
    template <std::size_t D, bool MARK, class F, std::size_t... K>
    std::size_t run_aligned(F& f, std::size_t n, std::index_sequence<K...>) const {
        const auto* driver = std::get<D>(m_pools);
        const bool holes =
            ((std::get<K>(m_pools)->dense_size() != std::get<K>(m_pools)->size()) || ...);
        if (holes) {
            return 0;
        }
        std::size_t aligned = n;
        const auto shrink = [&]<std::size_t J>(std::integral_constant<std::size_t, J>) {
            if constexpr (J != D) {
                aligned =
                    std::min<std::size_t>(aligned, driver->aligned_prefix(*std::get<J>(m_pools)));
            }
        };
        (shrink(std::integral_constant<std::size_t, K>{}), ...);
        const std::array<std::uint32_t, N> layouts{std::get<K>(m_pools)->layout_version()...};
        const Tick now = *m_now;
        constexpr bool WANTS_ENTITY = std::is_invocable_v<F&, Entity, T&...>;
        for (std::size_t first = 0; first < aligned; first += PoolBase::PAGE_SIZE) {
            const std::size_t page_index = first >> PoolBase::PAGE_BITS;
            const Entity* page = driver->entity_page(page_index);
            // Pages never move and each holds its values contiguously: index them directly.
            const std::tuple<T*...> values{&std::get<K>(m_pools)->at(first)...};
            const std::array<Tick*, N> ticks{changed_page_of<K, MARK>(page_index)...};
            const std::size_t count = std::min<std::size_t>(PoolBase::PAGE_SIZE, aligned - first);
            for (std::size_t k = 0; k < count; ++k) {
                if (((std::get<K>(m_pools)->layout_version() != layouts[K]) || ...)) {
                    return first + k; // f removed something: the general path takes over here
                }
                [[maybe_unused]] Entity e{};
                if constexpr (WANTS_ENTITY || NX > 0 || NF > 0) {
                    e = page[k];
                }
                if constexpr (NX > 0) {
                    if (excluded(e.index())) {
                        continue;
                    }
                }
                if constexpr (NF > 0) {
                    if (!passes(e.index(), now)) {
                        continue;
                    }
                }
                if constexpr (MARK) {
                    ((ticks[K] != nullptr ? (void)(ticks[K][k] = now) : (void)0), ...);
                }
                if constexpr (WANTS_ENTITY) {
                    f(e, std::get<K>(values)[k]...);
                } else {
                    f(std::get<K>(values)[k]...);
                }
            }
        }
        return aligned;
    }

    template <std::size_t D, bool MARK, class F, std::size_t... K>
    void run_sparse(F& f, std::size_t begin, std::size_t n, std::index_sequence<K...> seq) const {
        const auto* driver = std::get<D>(m_pools);
        const Tick now = *m_now;
        std::array<std::uint32_t, N> pos{};
        for (std::size_t first = begin; first < n;) {
            // Pages never move, so the page pointer survives additions made by f.
            const Entity* page = driver->entity_page(first >> PoolBase::PAGE_BITS);
            const std::size_t offset = first & (PoolBase::PAGE_SIZE - 1);
            const std::size_t count =
                std::min<std::size_t>(PoolBase::PAGE_SIZE - offset, n - first);
            for (std::size_t k = 0; k < count; ++k) {
                const Entity e = page[offset + k];
                if (e.is_null()) { // hole left by a removal during this iteration
                    continue;
                }
                const std::uint32_t index = e.index();
                if (!gather<D>(index, static_cast<std::uint32_t>(first + k), pos, seq)) {
                    continue;
                }
                if constexpr (NX > 0) {
                    if (excluded(index)) {
                        continue;
                    }
                }
                if constexpr (NF > 0) {
                    if (!passes(index, now)) {
                        continue;
                    }
                }
                if constexpr (MARK) {
                    (mark<K>(pos[K], now), ...);
                }
                if constexpr (std::is_invocable_v<F&, Entity, T&...>) {
                    f(e, std::get<K>(m_pools)->at(pos[K])...);
                } else {
                    static_assert(std::is_invocable_v<F&, T&...>,
                                  "each(f): f takes (Entity, T&...) or (T&...)");
                    f(std::get<K>(m_pools)->at(pos[K])...);
                }
            }
            first += count;
        }
    }

    // Changed ticks of page `page` of the K-th pool when the view writes that component.
    template <std::size_t K, bool MARK>
    [[nodiscard]] Tick* changed_page_of(std::size_t page) const {
        if constexpr (MARK && !std::is_const_v<std::tuple_element_t<K, std::tuple<T...>>>) {
            return std::get<K>(m_pools)->changed_page(page);
        } else {
            return nullptr;
        }
    }

    template <std::size_t K>
    void mark(std::uint32_t pos, Tick now) const {
        if constexpr (!std::is_const_v<std::tuple_element_t<K, std::tuple<T...>>>) {
            std::get<K>(m_pools)->mark_changed_at(pos, now);
        }
    }

    std::tuple<detail::PoolPtr<T>...> m_pools;
    std::array<const PoolBase*, NX> m_excluded;
    std::array<detail::TickFilter, NF> m_filters;
    const Tick* m_now;
    const Tick* m_last_run;
};

} // namespace ink::ecs
