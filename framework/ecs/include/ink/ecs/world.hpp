#pragma once
// The World: entities, their components (one sparse-set pool per type), world-level resources,
// typed event queues, add/remove hooks and change ticks. Single-threaded by design.

#include <ink/core/check.hpp>
#include <ink/ecs/entity.hpp>
#include <ink/ecs/events.hpp>
#include <ink/ecs/pool.hpp>
#include <ink/ecs/type_id.hpp>
#include <ink/ecs/view.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace ink::ecs {

/// Entities, components, resources, events and change ticks. Not copyable or movable (hooks and
/// views keep references to it and its pools).
class World {
  public:
    World();
    ~World();
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // ---- entities ----

    /// A new entity (a recycled index gets a bumped version). INK_CHECK past MAX_ENTITIES.
    [[nodiscard]] Entity create();
    /// Removes every component of `e` (running removal hooks) and frees its index.
    /// INK_CHECK if `e` is null or stale.
    void destroy(Entity e);
    /// Whether `e` is alive (false for NULL_ENTITY and for stale handles).
    [[nodiscard]] bool valid(Entity e) const {
        const std::uint32_t i = e.index();
        return i < m_slots.size() && m_slots[i] == e.id;
    }
    /// Number of alive entities.
    [[nodiscard]] std::size_t size() const { return m_alive; }
    /// Destroys every entity (hooks run); pools, resources and events stay.
    void clear();
    /// Calls f(Entity) for every alive entity, in index order.
    template <class F>
    void each_entity(F&& f) const {
        for (std::uint32_t i = 0; i < m_slots.size(); ++i) {
            if ((m_slots[i] & Entity::INDEX_MASK) == i) {
                f(Entity{m_slots[i]});
            }
        }
    }

    // ---- components ----

    /// Adds a T built from `args` to `e` and marks it Added and Changed; runs on_added hooks.
    /// INK_CHECK if `e` is stale or already has a T.
    template <class T, class... A>
    T& emplace(Entity e, A&&... args) {
        INK_CHECK(valid(e), "emplace: null or stale entity");
        Pool<T>& pool = storage<T>();
        INK_CHECK(!pool.contains(e), "emplace: entity already has this component");
        T& value = pool.construct(e, m_tick, std::forward<A>(args)...);
        if (pool.on_added().empty()) {
            return value;
        }
        run_hooks(pool.on_added(), e);
        T* after = pool.try_get(e); // a hook may have moved or removed it
        INK_CHECK(after != nullptr, "emplace: an on_added hook removed the component");
        return *after;
    }

    /// emplace() when absent; otherwise replaces the value and marks it Changed (no hooks).
    template <class T, class... A>
    T& emplace_or_replace(Entity e, A&&... args) {
        INK_CHECK(valid(e), "emplace_or_replace: null or stale entity");
        Pool<T>& pool = storage<T>();
        const std::uint32_t pos = pool.find(e.index());
        if (pos == PoolBase::NONE) {
            return emplace<T>(e, std::forward<A>(args)...);
        }
        pool.mark_changed_at(pos, m_tick);
        return pool.replace_at(pos, std::forward<A>(args)...);
    }

    /// Removes T from `e` (on_removed hooks run first). False when `e` has none or is stale.
    template <class T>
    bool remove(Entity e) {
        Pool<T>* pool = find_pool<T>();
        if (pool == nullptr || !pool->contains(e)) {
            return false;
        }
        pool->erase(*this, e);
        return true;
    }

    /// The T of `e`. INK_CHECK if `e` is stale or has none. Writing through it records no
    /// change; use patch() for that.
    template <class T>
    [[nodiscard]] T& get(Entity e) {
        T* value = try_get<T>(e);
        INK_CHECK(value != nullptr, "get: stale entity or component absent");
        return *value;
    }
    /// The T of `e`. INK_CHECK if `e` is stale or has none.
    template <class T>
    [[nodiscard]] const T& get(Entity e) const {
        const T* value = try_get<T>(e);
        INK_CHECK(value != nullptr, "get: stale entity or component absent");
        return *value;
    }
    /// The T of `e`, or nullptr when absent or `e` is stale.
    template <class T>
    [[nodiscard]] T* try_get(Entity e) {
        Pool<T>* pool = find_pool<T>();
        return pool != nullptr ? pool->try_get(e) : nullptr;
    }
    /// The T of `e`, or nullptr when absent or `e` is stale.
    template <class T>
    [[nodiscard]] const T* try_get(Entity e) const {
        const Pool<T>* pool = find_pool<T>();
        return pool != nullptr ? pool->try_get(e) : nullptr;
    }
    /// Whether `e` is alive and has a T.
    template <class T>
    [[nodiscard]] bool has(Entity e) const {
        const Pool<T>* pool = find_pool<T>();
        return pool != nullptr && pool->contains(e);
    }
    /// get() that marks the component Changed: the way to write a component outside a view.
    template <class T>
    T& patch(Entity e) {
        Pool<T>* pool = find_pool<T>();
        const std::uint32_t pos = pool != nullptr ? pool->find(e.index()) : PoolBase::NONE;
        INK_CHECK(pos != PoolBase::NONE && pool->dense_at(pos) == e,
                  "patch: stale entity or component absent");
        pool->mark_changed_at(pos, m_tick);
        return pool->at(pos);
    }
    /// Marks the T of `e` Changed without touching it. INK_CHECK as for get().
    template <class T>
    void mark_changed(Entity e) {
        (void)patch<T>(e);
    }
    /// Tick at which the T of `e` was added. INK_CHECK as for get().
    template <class T>
    [[nodiscard]] Tick added_tick(Entity e) const {
        return find_pool<T>()->added_at(checked_pos<T>(e));
    }
    /// Tick at which the T of `e` last changed. INK_CHECK as for get().
    template <class T>
    [[nodiscard]] Tick changed_tick(Entity e) const {
        return find_pool<T>()->changed_at(checked_pos<T>(e));
    }
    /// Whether `e` has a T added after `since` (default: the running system's last run).
    template <class T>
    [[nodiscard]] bool is_added(Entity e) const {
        return is_added_since<T>(e, m_last_run);
    }
    /// Whether `e` has a T added after `since`.
    template <class T>
    [[nodiscard]] bool is_added_since(Entity e, Tick since) const {
        return has<T>(e) && tick_is_newer(added_tick<T>(e), since, m_tick);
    }
    /// Whether `e` has a T changed after the running system's last run.
    template <class T>
    [[nodiscard]] bool is_changed(Entity e) const {
        return is_changed_since<T>(e, m_last_run);
    }
    /// Whether `e` has a T changed after `since`.
    template <class T>
    [[nodiscard]] bool is_changed_since(Entity e, Tick since) const {
        return has<T>(e) && tick_is_newer(changed_tick<T>(e), since, m_tick);
    }
    /// Number of entities with a T.
    template <class T>
    [[nodiscard]] std::size_t count() const {
        const Pool<T>* pool = find_pool<T>();
        return pool != nullptr ? pool->size() : 0;
    }

    /// The pool of T, created on first use (for systems that do their own lookups).
    template <class T>
    Pool<T>& storage() {
        const std::uint32_t id = type_id<T>();
        if (id >= m_pools.size()) {
            m_pools.resize(id + 1);
        }
        std::unique_ptr<PoolBase>& slot = m_pools[id];
        if (!slot) [[unlikely]] {
            slot = std::make_unique<Pool<T>>();
            m_pool_list.push_back(slot.get());
        }
        return static_cast<Pool<T>&>(*slot);
    }
    /// The pool of T, or nullptr when no T was ever added.
    template <class T>
    [[nodiscard]] const Pool<T>* storage() const {
        return find_pool<T>();
    }

    // ---- views ----

    /// Entities with every T; filters: ecs::exclude<X...>, ecs::changed<U>, ecs::added<U>
    /// (and their *_since forms). `const T` gives read-only access (see view.hpp for rules).
    template <class... T, class... F>
    [[nodiscard]] auto view(F... filters) {
        static_assert((detail::FilterTraits<F>::VALID && ...),
                      "view filters: ecs::exclude, ecs::changed, ecs::added");
        return make_view<T...>(
            std::tuple<detail::PoolPtr<T>...>(&storage<std::remove_const_t<T>>()...), filters...);
    }
    /// Read-only view: every component is const.
    template <class... T, class... F>
    [[nodiscard]] auto view(F... filters) const {
        static_assert((detail::FilterTraits<F>::VALID && ...),
                      "view filters: ecs::exclude, ecs::changed, ecs::added");
        return make_view<const T...>(
            std::tuple<detail::PoolPtr<const T>...>(find_pool<std::remove_const_t<T>>()...),
            filters...);
    }

    // ---- resources ----

    /// Creates (or replaces) the world's T.
    template <class T, class... A>
    T& set_resource(A&&... args) {
        const std::uint32_t id = type_id<T>();
        if (id >= m_resources.size()) {
            m_resources.resize(id + 1);
        }
        auto holder = std::make_unique<ResourceHolder<T>>(std::forward<A>(args)...);
        T& value = holder->value;
        m_resources[id] = std::move(holder);
        return value;
    }
    /// The world's T. INK_CHECK when absent.
    template <class T>
    [[nodiscard]] T& resource() {
        T* value = try_resource<T>();
        INK_CHECK(value != nullptr, "resource: not set");
        return *value;
    }
    /// The world's T. INK_CHECK when absent.
    template <class T>
    [[nodiscard]] const T& resource() const {
        const T* value = try_resource<T>();
        INK_CHECK(value != nullptr, "resource: not set");
        return *value;
    }
    /// The world's T, or nullptr.
    template <class T>
    [[nodiscard]] T* try_resource() {
        const std::uint32_t id = type_id<T>();
        if (id >= m_resources.size() || !m_resources[id]) {
            return nullptr;
        }
        return &static_cast<ResourceHolder<T>&>(*m_resources[id]).value;
    }
    /// The world's T, or nullptr.
    template <class T>
    [[nodiscard]] const T* try_resource() const {
        return const_cast<World*>(this)->try_resource<T>();
    }
    /// Whether the world has a T.
    template <class T>
    [[nodiscard]] bool has_resource() const {
        return try_resource<T>() != nullptr;
    }
    /// Destroys the world's T; false when there was none.
    template <class T>
    bool remove_resource() {
        const std::uint32_t id = type_id<T>();
        if (id >= m_resources.size() || !m_resources[id]) {
            return false;
        }
        m_resources[id].reset();
        return true;
    }

    // ---- events ----

    /// The queue of E events, created on first use.
    template <class E>
    Events<E>& events() {
        const std::uint32_t id = type_id<E>();
        if (id >= m_events.size()) {
            m_events.resize(id + 1);
        }
        std::unique_ptr<EventsBase>& slot = m_events[id];
        if (!slot) {
            slot = std::make_unique<Events<E>>();
            m_event_list.push_back(slot.get());
        }
        return static_cast<Events<E>&>(*slot);
    }
    /// Shorthand for events<E>().send(event).
    template <class E>
    void send(E event) {
        events<E>().send(std::move(event));
    }
    /// Frame end for every queue (see events.hpp); Schedule::run_frame calls it.
    void update_events();

    // ---- hooks ----

    /// Runs `hook(world, e)` after a T is added to e (the component is readable).
    template <class T>
    void on_added(ComponentHook hook) {
        storage<T>().on_added().push_back(std::move(hook));
    }
    /// Runs `hook(world, e)` before a T is removed from e, by remove() or destroy().
    template <class T>
    void on_removed(ComponentHook hook) {
        storage<T>().on_removed().push_back(std::move(hook));
    }

    // ---- change ticks ----

    /// The current change tick: what changes made now are stamped with.
    [[nodiscard]] Tick change_tick() const { return m_tick; }
    /// The running system's last-run tick (0 outside run_system: every change counts).
    [[nodiscard]] Tick last_run() const { return m_last_run; }
    /// Runs fn(world) as a system that last ran at `last_run` (the default since-tick of the
    /// changed/added filters), then sets `last_run` to now and advances the tick.
    template <class F>
    void run_system(Tick& last_run, F&& fn) {
        if (last_run != 0) {
            last_run = clamp_tick_age(last_run, m_tick);
        }
        const Tick outer = m_last_run;
        m_last_run = last_run;
        fn(*this);
        m_last_run = outer;
        last_run = m_tick;
        increment_change_tick();
    }
    /// Advances the change tick (skipping 0); clamps old ticks every CHECK_INTERVAL ticks.
    Tick increment_change_tick();
    /// Clamps every component tick older than MAX_TICK_AGE, so 32-bit wrap stays harmless.
    void check_change_ticks();
    /// Sets the change tick (tests and tools: to exercise wrap-around and clamping).
    void set_change_tick(Tick tick);
    /// Ticks between automatic check_change_ticks() calls.
    static constexpr Tick CHECK_INTERVAL = 1u << 29;

  private:
    struct ResourceBase {
        virtual ~ResourceBase() = default;
    };
    template <class T>
    struct ResourceHolder final : ResourceBase {
        template <class... A>
        explicit ResourceHolder(A&&... args) : value(std::forward<A>(args)...) {}
        T value;
    };

    template <class T>
    [[nodiscard]] Pool<T>* find_pool() const {
        const std::uint32_t id = type_id<T>();
        return id < m_pools.size() ? static_cast<Pool<T>*>(m_pools[id].get()) : nullptr;
    }
    template <class T>
    [[nodiscard]] std::uint32_t checked_pos(Entity e) const {
        const Pool<T>* pool = find_pool<T>();
        const std::uint32_t pos = pool != nullptr ? pool->find(e.index()) : PoolBase::NONE;
        INK_CHECK(pos != PoolBase::NONE && pool->dense_at(pos) == e,
                  "stale entity or component absent");
        return pos;
    }

    template <class... T, class Pools, class... F>
    [[nodiscard]] auto make_view(Pools pools, const F&... filters) const {
        constexpr std::size_t nx = (std::size_t{0} + ... + detail::FilterTraits<F>::EXCLUDES);
        constexpr std::size_t nf = (std::size_t{0} + ... + detail::FilterTraits<F>::TICKS);
        std::array<const PoolBase*, nx> excluded{};
        std::array<detail::TickFilter, nf> ticks{};
        [[maybe_unused]] std::size_t xi = 0;
        [[maybe_unused]] std::size_t fi = 0;
        (add_filter(filters, excluded, xi, ticks, fi), ...);
        return View<nx, nf, T...>(pools, excluded, ticks, &m_tick, &m_last_run);
    }
    template <class... X, class XA, class FA>
    void add_filter(exclude_t<X...>, XA& excluded, std::size_t& xi, FA&, std::size_t&) const {
        ((excluded[xi++] = find_pool<X>()), ...);
    }
    template <class U, bool ADDED, class XA, class FA>
    void add_filter(tick_filter_t<U, ADDED> f, XA&, std::size_t&, FA& ticks,
                    std::size_t& fi) const {
        ticks[fi++] = detail::TickFilter{find_pool<U>(), f.since, f.explicit_since, ADDED};
    }

    void run_hooks(std::vector<ComponentHook>& hooks, Entity e);

    // Destruction runs bottom-up: pools (components) first, then events, then resources.
    std::vector<std::unique_ptr<ResourceBase>> m_resources;
    std::vector<std::unique_ptr<EventsBase>> m_events;
    std::vector<EventsBase*> m_event_list;
    std::vector<std::unique_ptr<PoolBase>> m_pools; ///< by type_id; null for unused types
    std::vector<PoolBase*> m_pool_list;             ///< existing pools, in creation order
    /// Alive: the entity id (index == slot). Free: bumped version | next free index.
    std::vector<std::uint32_t> m_slots;
    std::uint32_t m_free_head = Entity::INDEX_MASK;
    std::size_t m_alive = 0;
    Tick m_tick = 1;
    Tick m_last_run = 0;
    Tick m_last_check = 1;
};

} // namespace ink::ecs
