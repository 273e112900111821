#include "transform_cache.hpp"

#include <ink/scene/hierarchy.hpp>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace ink::scene {

namespace {

/// Marks a world whose hierarchy hooks are installed.
struct HierarchyHooks {};

void erase_child(ecs::World& world, ecs::Entity parent, ecs::Entity child) {
    if (Children* children = world.try_get<Children>(parent)) {
        auto& list = children->entities;
        list.erase(std::remove(list.begin(), list.end(), child), list.end());
    }
}

// Called before `e` leaves `pool`: swap-and-pop will move the last element into e's position.
// Patches that slot and keeps the cache's layout version in step; when the cache is already
// behind (or the pool is locked, leaving a hole to compact later) propagation repairs instead.
void patch_moved(detail::TransformCache& cache, const ecs::PoolBase& pool, ecs::Entity e,
                 std::uint32_t& layout, std::uint32_t detail::TransformCache::Slot::*field) {
    if (pool.locked() || layout != pool.layout_version()) {
        return;
    }
    const ecs::Entity moved = pool.dense_at(pool.dense_size() - 1);
    if (moved != e) {
        const std::int32_t ms = cache.find(moved);
        if (ms == detail::TransformCache::NO_SLOT) {
            return;
        }
        cache.slots[static_cast<std::size_t>(ms)].*field = pool.find(e.index());
    }
    layout = pool.layout_version() + 1; // the removal about to happen bumps it once
}

void touch_transform(ecs::World& world, ecs::Entity e) {
    if (world.has<Transform>(e)) {
        world.mark_changed<Transform>(e);
    }
}

} // namespace

void install_hierarchy_hooks(ecs::World& world) {
    if (world.has_resource<HierarchyHooks>()) {
        return;
    }
    world.set_resource<HierarchyHooks>();
    using detail::TransformCache;
    world.on_removed<Parent>([](ecs::World& w, ecs::Entity child) {
        erase_child(w, w.get<Parent>(child).entity, child);
        if (TransformCache* cache = detail::transform_cache(w); cache != nullptr && cache->valid) {
            if (const std::int32_t s = cache->find(child); s != TransformCache::NO_SLOT) {
                cache->slots[static_cast<std::size_t>(s)].parent = TransformCache::NO_SLOT;
            } else {
                // A node without Transform: its descendants now hang from the root level.
                detail::relink_subtree(w, *cache, child, TransformCache::NO_SLOT);
            }
        }
    });
    world.on_removed<Children>([](ecs::World& w, ecs::Entity parent) {
        // Move the list out first: removing each child's Parent calls back into erase_child.
        const std::vector<ecs::Entity> kids = std::move(w.get<Children>(parent).entities);
        for (ecs::Entity kid : kids) {
            const Parent* link = w.try_get<Parent>(kid);
            if (link != nullptr && link->entity == parent) {
                w.remove<Parent>(kid);
                touch_transform(w, kid); // orphaned: becomes a root, keeps its local Transform
            }
        }
    });
    world.on_added<Transform>([](ecs::World& w, ecs::Entity e) {
        TransformCache* cache = detail::transform_cache(w);
        if (cache == nullptr || !cache->valid) {
            return;
        }
        // A new slot after its parent's (and its subtree re-linked below it).
        detail::relink_subtree(w, *cache, e, detail::effective_slot(w, *cache, parent_of(w, e)));
    });
    world.on_removed<Transform>([](ecs::World& w, ecs::Entity e) {
        TransformCache* cache = detail::transform_cache(w);
        if (cache == nullptr || !cache->valid) {
            return;
        }
        if (const std::int32_t s = cache->find(e); s != TransformCache::NO_SLOT) {
            cache->slots[static_cast<std::size_t>(s)].entity = ecs::NULL_ENTITY;
            ++cache->dead;
        }
        if (const Children* kids = w.try_get<Children>(e)) {
            // Its descendants now hang from its nearest ancestor with a Transform.
            const std::int32_t above = detail::effective_slot(w, *cache, parent_of(w, e));
            for (ecs::Entity kid : kids->entities) {
                if (w.valid(kid)) {
                    detail::relink_subtree(w, *cache, kid, above);
                }
            }
        }
        const ecs::Pool<Transform>& pool = w.storage<Transform>();
        patch_moved(*cache, pool, e, cache->transform_layout, &TransformCache::Slot::tpos);
    });
    world.on_added<WorldTransform>([](ecs::World& w, ecs::Entity e) {
        TransformCache* cache = detail::transform_cache(w);
        if (cache == nullptr || !cache->valid) {
            return;
        }
        if (const std::int32_t s = cache->find(e); s != TransformCache::NO_SLOT) {
            TransformCache::Slot& slot = cache->slots[static_cast<std::size_t>(s)];
            slot.wpos = w.storage<WorldTransform>().find(e.index());
            slot.force = true; // a fresh WorldTransform holds no propagated value yet
        }
    });
    world.on_removed<WorldTransform>([](ecs::World& w, ecs::Entity e) {
        TransformCache* cache = detail::transform_cache(w);
        if (cache == nullptr || !cache->valid) {
            return;
        }
        if (const std::int32_t s = cache->find(e); s != TransformCache::NO_SLOT) {
            TransformCache::Slot& slot = cache->slots[static_cast<std::size_t>(s)];
            slot.wpos = ecs::PoolBase::NONE;
            slot.force = true;
        }
        const ecs::Pool<WorldTransform>& pool = w.storage<WorldTransform>();
        patch_moved(*cache, pool, e, cache->world_layout, &TransformCache::Slot::wpos);
    });
}

namespace detail {

void relink_subtree(const ecs::World& world, TransformCache& cache, ecs::Entity root,
                    std::int32_t parent_slot) {
    const ecs::Pool<Transform>* transforms = world.storage<Transform>();
    const ecs::Pool<WorldTransform>* worlds = world.storage<WorldTransform>();
    struct Item {
        ecs::Entity entity;
        std::int32_t parent_slot;
    };
    std::vector<Item> stack{{root, parent_slot}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        std::int32_t mine = item.parent_slot;
        const std::int32_t old = cache.find(item.entity);
        if (old != TransformCache::NO_SLOT) {
            cache.slots[static_cast<std::size_t>(old)].entity = ecs::NULL_ENTITY;
            ++cache.dead;
        }
        if (transforms != nullptr && transforms->contains(item.entity)) {
            const std::uint32_t index = item.entity.index();
            mine = static_cast<std::int32_t>(cache.slots.size());
            cache.bind(item.entity, cache.slots.size());
            cache.slots.push_back({item.entity, transforms->find(index),
                                   worlds != nullptr ? worlds->find(index) : ecs::PoolBase::NONE,
                                   item.parent_slot, true});
        }
        if (const Children* kids = world.try_get<Children>(item.entity)) {
            for (auto it = kids->entities.rbegin(); it != kids->entities.rend(); ++it) {
                if (world.valid(*it)) {
                    stack.push_back({*it, mine});
                }
            }
        }
    }
}

std::int32_t effective_slot(const ecs::World& world, const TransformCache& cache, ecs::Entity e) {
    for (ecs::Entity n = e; !n.is_null(); n = parent_of(world, n)) {
        if (const std::int32_t s = cache.find(n); s != TransformCache::NO_SLOT) {
            return s;
        }
    }
    return TransformCache::NO_SLOT;
}
} // namespace detail

ecs::Entity parent_of(const ecs::World& world, ecs::Entity e) {
    const Parent* link = world.try_get<Parent>(e);
    return link != nullptr && world.valid(link->entity) ? link->entity : ecs::NULL_ENTITY;
}

bool is_ancestor(const ecs::World& world, ecs::Entity ancestor, ecs::Entity e) {
    std::uint32_t steps = 0;
    for (ecs::Entity p = parent_of(world, e); !p.is_null(); p = parent_of(world, p)) {
        if (p == ancestor) {
            return true;
        }
        INK_CHECK(++steps < ecs::Entity::MAX_ENTITIES, "is_ancestor: hierarchy has a cycle");
    }
    return false;
}

Result<void> set_parent(ecs::World& world, ecs::Entity child, ecs::Entity parent, Reparent mode) {
    if (!world.valid(child) || !world.valid(parent)) {
        return error(ErrorKind::InvalidInput, "set_parent: null or stale entity");
    }
    if (child == parent) {
        return error(ErrorKind::InvalidInput, "set_parent: an entity cannot be its own parent");
    }
    if (is_ancestor(world, child, parent)) {
        return error(ErrorKind::InvalidInput,
                     "set_parent: entity " + std::to_string(parent.index()) +
                         " is a descendant of entity " + std::to_string(child.index()) +
                         "; parenting would create a cycle");
    }
    install_hierarchy_hooks(world);
    const ecs::Entity current = parent_of(world, child);
    if (current == parent) {
        return {};
    }
    const bool keep_world = mode == Reparent::KeepWorld && world.has<Transform>(child);
    glm::mat4 local(1.0f);
    if (keep_world) {
        local =
            glm::inverse(compute_world_matrix(world, parent)) * compute_world_matrix(world, child);
    }
    if (!current.is_null()) {
        erase_child(world, current, child);
    }
    world.emplace_or_replace<Parent>(child, parent);
    if (detail::TransformCache* cache = detail::transform_cache(world);
        cache != nullptr && cache->valid) {
        // Re-link in place when the new parent's slot comes first, else move the subtree.
        const std::int32_t s = cache->find(child);
        const std::int32_t p = detail::effective_slot(world, *cache, parent);
        if (s != detail::TransformCache::NO_SLOT && p < s) {
            cache->slots[static_cast<std::size_t>(s)].parent = p;
        } else {
            detail::relink_subtree(world, *cache, child, p);
        }
    }
    Children* children = world.try_get<Children>(parent);
    if (children == nullptr) {
        children = &world.emplace<Children>(parent);
    }
    children->entities.push_back(child);
    if (keep_world) {
        world.patch<Transform>(child) = decompose(local);
    } else {
        touch_transform(world, child);
    }
    return {};
}

void clear_parent(ecs::World& world, ecs::Entity child, Reparent mode) {
    if (!world.valid(child) || !world.has<Parent>(child)) {
        return;
    }
    install_hierarchy_hooks(world);
    const bool keep_world = mode == Reparent::KeepWorld && world.has<Transform>(child);
    const glm::mat4 placed = keep_world ? compute_world_matrix(world, child) : glm::mat4(1.0f);
    world.remove<Parent>(child); // the hook erases it from the parent's Children
    if (keep_world) {
        world.patch<Transform>(child) = decompose(placed);
    } else {
        touch_transform(world, child);
    }
}

std::vector<ecs::Entity> subtree(const ecs::World& world, ecs::Entity root) {
    std::vector<ecs::Entity> order;
    if (!world.valid(root)) {
        return order;
    }
    std::vector<ecs::Entity> stack{root};
    while (!stack.empty()) {
        const ecs::Entity e = stack.back();
        stack.pop_back();
        order.push_back(e);
        if (const Children* children = world.try_get<Children>(e)) {
            stack.insert(stack.end(), children->entities.rbegin(), children->entities.rend());
        }
    }
    return order;
}

void destroy_recursive(ecs::World& world, ecs::Entity root) {
    for (ecs::Entity e :
         subtree(world, root)) { // parents first: their hooks orphan the rest cheaply
        if (world.valid(e)) {
            world.destroy(e);
        }
    }
}

glm::mat4 local_matrix(const Transform& t) {
    const glm::mat3 r = glm::mat3_cast(t.rotation);
    glm::mat4 m(1.0f);
    m[0] = glm::vec4(r[0] * t.scale.x, 0.0f);
    m[1] = glm::vec4(r[1] * t.scale.y, 0.0f);
    m[2] = glm::vec4(r[2] * t.scale.z, 0.0f);
    m[3] = glm::vec4(t.translation, 1.0f);
    return m;
}

glm::mat4 compute_world_matrix(const ecs::World& world, ecs::Entity e) {
    glm::mat4 m(1.0f);
    std::uint32_t steps = 0;
    for (ecs::Entity node = e; world.valid(node); node = parent_of(world, node)) {
        if (const Transform* t = world.try_get<Transform>(node)) {
            m = local_matrix(*t) * m;
        }
        INK_CHECK(++steps <= ecs::Entity::MAX_ENTITIES, "compute_world_matrix: cycle");
    }
    return m;
}

Transform decompose(const glm::mat4& matrix) {
    Transform t;
    t.translation = glm::vec3(matrix[3]);
    glm::vec3 axis[3] = {glm::vec3(matrix[0]), glm::vec3(matrix[1]), glm::vec3(matrix[2])};
    for (int i = 0; i < 3; ++i) {
        t.scale[i] = glm::length(axis[i]);
    }
    if (glm::determinant(glm::mat3(axis[0], axis[1], axis[2])) < 0.0f) {
        t.scale.x = -t.scale.x;
    }
    const glm::vec3 fallback[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i) {
        axis[i] = std::abs(t.scale[i]) > 1e-12f ? axis[i] / t.scale[i] : fallback[i];
    }
    t.rotation = glm::normalize(glm::quat_cast(glm::mat3(axis[0], axis[1], axis[2])));
    return t;
}

} // namespace ink::scene
