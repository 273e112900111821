#include "transform_cache.hpp"

#include <ink/scene/components.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/scene/transform_system.hpp>

#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <vector>

namespace ink::scene {

namespace {

using detail::TransformCache;

/// parent * translate(t) * rotate(r) * scale(s), using that both are affine.
glm::mat4 compose(const glm::mat4& parent, const Transform& t) {
    const glm::mat3 r = glm::mat3_cast(t.rotation);
    const glm::vec3 c0 = r[0] * t.scale.x;
    const glm::vec3 c1 = r[1] * t.scale.y;
    const glm::vec3 c2 = r[2] * t.scale.z;
    glm::mat4 m;
    m[0] = parent[0] * c0.x + parent[1] * c0.y + parent[2] * c0.z;
    m[1] = parent[0] * c1.x + parent[1] * c1.y + parent[2] * c1.z;
    m[2] = parent[0] * c2.x + parent[1] * c2.y + parent[2] * c2.z;
    m[3] = parent[0] * t.translation.x + parent[1] * t.translation.y + parent[2] * t.translation.z +
           parent[3];
    return m;
}

/// Rebuilds the slots: depth-first from every entity without a parent, so parents come first.
/// Reorders the Transform and WorldTransform pools to match; every slot is recomputed next.
void rebuild(ecs::World& world, TransformCache& cache) {
    const ecs::Pool<Transform>& transforms = world.storage<Transform>();
    const ecs::Pool<WorldTransform>& worlds = world.storage<WorldTransform>();
    const ecs::Pool<Children>& children = world.storage<Children>();
    cache.slots.clear();
    cache.dead = 0;
    std::vector<std::uint8_t> seen; // by entity index
    struct Item {
        ecs::Entity entity;
        std::int32_t parent_slot;
    };
    std::vector<Item> stack;
    const auto walk = [&](ecs::Entity root) {
        stack.push_back({root, TransformCache::NO_SLOT});
        while (!stack.empty()) {
            const Item item = stack.back();
            stack.pop_back();
            const std::uint32_t index = item.entity.index();
            if (index >= seen.size()) {
                seen.resize(index + 1, 0);
            }
            if (seen[index] != 0) {
                continue;
            }
            seen[index] = 1;
            std::int32_t mine = item.parent_slot; // nodes without Transform pass through
            const std::uint32_t tpos = transforms.find(index);
            if (tpos != ecs::PoolBase::NONE) {
                // force: the edits that led here (a middle node losing or gaining its
                // Transform) can move nodes whose own Transform did not change.
                mine = static_cast<std::int32_t>(cache.slots.size());
                cache.bind(item.entity, cache.slots.size());
                cache.slots.push_back(
                    {item.entity, tpos, worlds.find(index), item.parent_slot, true});
            }
            if (const Children* kids = children.try_get(item.entity)) {
                for (auto it = kids->entities.rbegin(); it != kids->entities.rend(); ++it) {
                    if (world.valid(*it)) {
                        stack.push_back({*it, mine});
                    }
                }
            }
        }
    };
    const auto roots_of = [&](const ecs::PoolBase& pool) {
        for (std::size_t pos = 0; pos < pool.dense_size(); ++pos) {
            const ecs::Entity e = pool.dense_at(pos);
            if (parent_of(world, e).is_null()) {
                walk(e);
            }
        }
    };
    roots_of(transforms);
    roots_of(children);
    // Anything still unseen hangs off an inconsistent Parent link: treat it as a root.
    for (std::size_t pos = 0; pos < transforms.dense_size(); ++pos) {
        const ecs::Entity e = transforms.dense_at(pos);
        if (e.index() >= seen.size() || seen[e.index()] == 0) {
            walk(e);
        }
    }
    // Lay both pools out in slot order, so the propagation pass walks memory forwards.
    std::vector<ecs::Entity> order;
    order.reserve(cache.slots.size());
    for (const TransformCache::Slot& slot : cache.slots) {
        order.push_back(slot.entity);
    }
    world.storage<Transform>().arrange(order);
    world.storage<WorldTransform>().arrange(order);
    for (TransformCache::Slot& slot : cache.slots) {
        slot.tpos = transforms.find(slot.entity.index());
        slot.wpos = worlds.find(slot.entity.index());
    }
    cache.transform_layout = transforms.layout_version();
    cache.world_layout = worlds.layout_version();
    cache.valid = true;
}

/// Re-finds packed positions after pools moved elements (removals the hooks could not patch).
void repair(const ecs::World& world, TransformCache& cache) {
    const ecs::Pool<Transform>& transforms = *world.storage<Transform>();
    const ecs::Pool<WorldTransform>& worlds = *world.storage<WorldTransform>();
    for (TransformCache::Slot& slot : cache.slots) {
        if (slot.entity.is_null()) {
            continue;
        }
        if (slot.tpos >= transforms.dense_size() || transforms.dense_at(slot.tpos) != slot.entity) {
            slot.tpos = transforms.find(slot.entity.index());
            if (slot.tpos == ecs::PoolBase::NONE) {
                slot.entity = ecs::NULL_ENTITY;
                ++cache.dead;
                continue;
            }
        }
        if (slot.wpos != ecs::PoolBase::NONE &&
            (slot.wpos >= worlds.dense_size() || worlds.dense_at(slot.wpos) != slot.entity)) {
            slot.wpos = worlds.find(slot.entity.index());
            slot.force = slot.force || slot.wpos == ecs::PoolBase::NONE;
        }
    }
    cache.transform_layout = transforms.layout_version();
    cache.world_layout = worlds.layout_version();
}

void propagate(ecs::World& world, TransformPropagation& stats, TransformCache& cache) {
    stats.updated = 0;
    stats.subtrees = 0;
    ecs::Pool<Transform>& transforms = world.storage<Transform>();
    ecs::Pool<WorldTransform>& worlds = world.storage<WorldTransform>();
    INK_CHECK(!transforms.locked() && !worlds.locked(),
              "propagate_transforms: not while a view iterates Transform or WorldTransform");
    const ecs::Tick since = world.last_run();
    const ecs::Tick now = world.change_tick();

    if (cache.valid && cache.dead > 64 && cache.dead * 2 > cache.slots.size()) {
        cache.invalidate(); // mostly dead slots: compact by rebuilding
    }
    if (!cache.valid) {
        rebuild(world, cache);
        ++stats.rebuilds;
    } else if (cache.transform_layout != transforms.layout_version() ||
               cache.world_layout != worlds.layout_version()) {
        repair(world, cache);
    }

    // One forward pass: a slot is dirty when its Transform changed or its parent slot is dirty.
    cache.dirty.assign(cache.slots.size(), 0);
    static const glm::mat4 IDENTITY(1.0f);
    for (std::size_t i = 0; i < cache.slots.size(); ++i) {
        const TransformCache::Slot slot = cache.slots[i];
        if (slot.entity.is_null()) {
            continue;
        }
        const bool parent_dirty =
            slot.parent >= 0 && cache.dirty[static_cast<std::size_t>(slot.parent)];
        if (!parent_dirty && !slot.force &&
            !ecs::tick_is_newer(transforms.changed_at(slot.tpos), since, now)) {
            continue;
        }
        cache.dirty[i] = 1;
        stats.subtrees += parent_dirty ? 0 : 1;
        std::uint32_t wpos = slot.wpos;
        if (wpos == ecs::PoolBase::NONE) {
            world.emplace<WorldTransform>(slot.entity); // the on_added hook fills in the slot
            wpos = worlds.find(slot.entity.index());
            cache.slots[i].wpos = wpos;
        }
        cache.slots[i].force = false;
        const glm::mat4& above =
            slot.parent >= 0
                ? worlds.at(cache.slots[static_cast<std::size_t>(slot.parent)].wpos).matrix
                : IDENTITY;
        worlds.at(wpos).matrix = compose(above, transforms.at(slot.tpos));
        worlds.mark_changed_at(wpos, now);
        ++stats.updated;
    }
}

} // namespace

void propagate_transforms(ecs::World& world) {
    install_hierarchy_hooks(world);
    TransformPropagation* stats = world.try_resource<TransformPropagation>();
    if (stats == nullptr) {
        stats = &world.set_resource<TransformPropagation>();
    }
    TransformCache* cache = detail::transform_cache(world);
    if (cache == nullptr) {
        cache = &world.set_resource<TransformCache>();
    }
    world.run_system(stats->last_run, [&](ecs::World& w) { propagate(w, *stats, *cache); });
}

void add_transform_system(ecs::Schedule& schedule) {
    schedule.add_system(ecs::Stage::PostUpdate, std::string(TRANSFORM_SYSTEM),
                        propagate_transforms);
}

} // namespace ink::scene
