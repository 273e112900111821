#include <ink/ecs/world.hpp>

namespace ink::ecs {

World::World() = default;

World::~World() {
    // Pools go before events and resources (member order); no hooks run at teardown.
    m_pools.clear();
}

Entity World::create() {
    std::uint32_t index = m_free_head;
    if (index != Entity::INDEX_MASK) {
        const std::uint32_t slot = m_slots[index];
        m_free_head = slot & Entity::INDEX_MASK;
        m_slots[index] = (slot & ~Entity::INDEX_MASK) | index;
    } else {
        INK_CHECK(m_slots.size() < Entity::MAX_ENTITIES, "create: too many entities");
        index = static_cast<std::uint32_t>(m_slots.size());
        m_slots.push_back(index); // version 0
    }
    ++m_alive;
    return Entity{m_slots[index]};
}

void World::destroy(Entity e) {
    INK_CHECK(valid(e), "destroy: null or stale entity");
    bool hooked = false;
    for (std::size_t i = 0; i < m_pool_list.size(); ++i) { // hooks may create pools
        PoolBase* pool = m_pool_list[i];
        if (pool->contains(e)) {
            hooked = hooked || pool->has_remove_hooks();
            pool->erase(*this, e);
        }
    }
    if (hooked) {
        // A hook may have destroyed `e` itself, or added a component back; sweep until clean.
        if (!valid(e)) {
            return;
        }
        for (bool again = true; again;) {
            again = false;
            for (std::size_t i = 0; i < m_pool_list.size(); ++i) {
                if (m_pool_list[i]->contains(e)) {
                    m_pool_list[i]->erase(*this, e);
                    again = true;
                }
            }
        }
        if (!valid(e)) {
            return;
        }
    }
    const std::uint32_t index = e.index();
    const std::uint32_t version = (e.version() + 1) & Entity::VERSION_MASK;
    m_slots[index] = (version << Entity::INDEX_BITS) | m_free_head;
    m_free_head = index;
    --m_alive;
}

void World::clear() {
    // each_entity re-reads every slot as it goes, so hooks that destroy or create are fine.
    each_entity([this](Entity e) { destroy(e); });
}

void World::update_events() {
    for (EventsBase* events : m_event_list) {
        events->update();
    }
}

void World::run_hooks(std::vector<ComponentHook>& hooks, Entity e) {
    for (std::size_t i = 0; i < hooks.size(); ++i) {
        hooks[i](*this, e);
    }
}

Tick World::increment_change_tick() {
    if (++m_tick == 0) {
        m_tick = 1; // 0 means "never ran"
    }
    if (static_cast<Tick>(m_tick - m_last_check) >= CHECK_INTERVAL) {
        check_change_ticks();
    }
    return m_tick;
}

void World::check_change_ticks() {
    for (PoolBase* pool : m_pool_list) {
        pool->clamp_ticks(m_tick);
    }
    if (m_last_run != 0) {
        m_last_run = clamp_tick_age(m_last_run, m_tick);
    }
    m_last_check = m_tick;
}

void World::set_change_tick(Tick tick) {
    m_tick = tick == 0 ? 1 : tick; // the periodic clamp runs at the next increment if due
}

} // namespace ink::ecs
