#include "scene_test_util.hpp"

#include <ink/ecs/schedule.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/scene/transform_system.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::Tick;
using ink::ecs::World;
using namespace ink::scene;
using ink::scene::test::make_transform;
using ink::scene::test::near;

glm::mat4 translation(glm::vec3 t) {
    return glm::translate(glm::mat4(1.0f), t);
}

struct ScenePropagation : ::testing::Test {
    Entity node(glm::vec3 t, Entity parent = ink::ecs::NULL_ENTITY, float angle = 0.0f,
                float scale = 1.0f) {
        const Entity e = world.create();
        world.emplace<Transform>(e, make_transform(t, angle, {0, 0, 1}, scale));
        if (!parent.is_null()) {
            EXPECT_TRUE(set_parent(world, e, parent).ok());
        }
        return e;
    }
    const glm::mat4& world_of(Entity e) { return world.get<WorldTransform>(e).matrix; }
    const TransformPropagation& stats() { return world.resource<TransformPropagation>(); }
    World world;
};

TEST_F(ScenePropagation, WritesParentTimesLocalForTheWholeChain) {
    const Entity root = node({10, 0, 0}, ink::ecs::NULL_ENTITY, glm::radians(90.0f), 2.0f);
    const Entity child = node({1, 0, 0}, root);
    const Entity grandchild = node({0, 1, 0}, child, glm::radians(-90.0f), 0.5f);
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(root), local_matrix(world.get<Transform>(root))));
    // root rotates +x onto +y and doubles: child sits at (10, 2, 0).
    EXPECT_TRUE(near(world_of(child),
                     translation({10, 2, 0}) *
                         glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 0, 1)) *
                         glm::scale(glm::mat4(1.0f), glm::vec3(2.0f))));
    EXPECT_TRUE(near(world_of(grandchild), compute_world_matrix(world, grandchild)));
    EXPECT_TRUE(near(glm::vec3(world_of(grandchild)[3]), glm::vec3(8, 2, 0)));
    EXPECT_EQ(stats().updated, 3u);
}

TEST_F(ScenePropagation, ParentFirstRegardlessOfCreationOrder) {
    // Children are created (and stored) before their parents.
    std::vector<Entity> chain(6);
    for (int i = 5; i >= 0; --i) {
        chain[i] = world.create();
        world.emplace<Transform>(chain[i], make_transform({1, 0, 0}));
    }
    for (int i = 1; i < 6; ++i) {
        ASSERT_TRUE(set_parent(world, chain[i], chain[i - 1]).ok());
    }
    propagate_transforms(world);
    for (int i = 0; i < 6; ++i) {
        EXPECT_TRUE(near(world_of(chain[i]), translation({static_cast<float>(i + 1), 0, 0})));
    }
}

TEST_F(ScenePropagation, UnchangedSubtreesAreSkipped) {
    // Two trees of 1 + 3 + 9 nodes each.
    const auto tree = [&](glm::vec3 at) {
        std::vector<Entity> nodes{node(at)};
        for (int i = 0; i < 3; ++i) {
            nodes.push_back(node({1, 0, 0}, nodes[0]));
            const Entity mid = nodes.back();
            for (int j = 0; j < 3; ++j) {
                nodes.push_back(node({0, 1, 0}, mid));
            }
        }
        return nodes;
    };
    const std::vector<Entity> a = tree({0, 0, 0});
    const std::vector<Entity> b = tree({100, 0, 0});
    propagate_transforms(world);
    EXPECT_EQ(stats().updated, 26u);

    propagate_transforms(world); // nothing changed: nothing visited
    EXPECT_EQ(stats().updated, 0u);
    EXPECT_EQ(stats().subtrees, 0u);

    const Tick before = world.change_tick();
    world.increment_change_tick(); // what happens from here on is "after before"
    world.patch<Transform>(a[1]).translation.x = 5.0f; // a mid node: itself + 3 leaves
    world.patch<Transform>(a[3]).translation.y = 2.0f; // one of those leaves: covered by a[1]
    propagate_transforms(world);
    EXPECT_EQ(stats().updated, 4u);
    EXPECT_EQ(stats().subtrees, 1u);
    // Proof by tick: only a[1] and its children got a new WorldTransform.
    for (std::size_t i = 0; i < a.size(); ++i) {
        const bool in_subtree = i >= 1 && i <= 4;
        EXPECT_EQ(world.is_changed_since<WorldTransform>(a[i], before), in_subtree) << i;
    }
    for (Entity e : b) {
        EXPECT_FALSE(world.is_changed_since<WorldTransform>(e, before));
    }
    EXPECT_TRUE(near(world_of(a[3]), translation({5, 2, 0})));
    EXPECT_TRUE(near(world_of(a[2]), translation({5, 1, 0})));
}

TEST_F(ScenePropagation, ReparentKeepLocalFollowsTheNewParent) {
    const Entity left = node({-10, 0, 0});
    const Entity right = node({10, 0, 0}, ink::ecs::NULL_ENTITY, glm::radians(90.0f));
    const Entity item = node({1, 0, 0}, left);
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(item), translation({-9, 0, 0})));
    ASSERT_TRUE(set_parent(world, item, right, Reparent::KeepLocal).ok());
    propagate_transforms(world);
    EXPECT_TRUE(near(glm::vec3(world_of(item)[3]), glm::vec3(10, 1, 0)));
    EXPECT_EQ(stats().updated, 1u); // only the moved node; right's subtree was otherwise clean
}

TEST_F(ScenePropagation, ReparentKeepWorldKeepsThePlacement) {
    const Entity left = node({-10, 0, 0}, ink::ecs::NULL_ENTITY, glm::radians(30.0f), 2.0f);
    const Entity right = node({10, 5, 0}, ink::ecs::NULL_ENTITY, glm::radians(-60.0f), 0.5f);
    const Entity item = node({1, 2, 3}, left, glm::radians(45.0f));
    const Entity leaf = node({0, 1, 0}, item);
    propagate_transforms(world);
    const glm::mat4 placed = world_of(item);
    const glm::mat4 leaf_placed = world_of(leaf);
    ASSERT_TRUE(set_parent(world, item, right, Reparent::KeepWorld).ok());
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(item), placed));
    EXPECT_TRUE(near(world_of(leaf), leaf_placed));
    EXPECT_EQ(parent_of(world, item), right);
    // Detaching with KeepWorld leaves it in place as a root.
    clear_parent(world, item, Reparent::KeepWorld);
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(item), placed));
    EXPECT_TRUE(near(local_matrix(world.get<Transform>(item)), placed));
    // Detaching with KeepLocal: the local transform becomes the world one.
    ASSERT_TRUE(set_parent(world, item, left).ok());
    clear_parent(world, item, Reparent::KeepLocal);
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(item), local_matrix(world.get<Transform>(item))));
}

TEST_F(ScenePropagation, RejectedCycleLeavesTransformsAlone) {
    const Entity a = node({1, 0, 0});
    const Entity b = node({1, 0, 0}, a);
    propagate_transforms(world);
    EXPECT_FALSE(set_parent(world, a, b).ok());
    propagate_transforms(world);
    EXPECT_EQ(stats().updated, 0u);
    EXPECT_TRUE(near(world_of(b), translation({2, 0, 0})));
}

TEST_F(ScenePropagation, OrphansBecomeRootsWhenTheirParentIsDestroyed) {
    const Entity parent = node({5, 0, 0});
    const Entity child = node({1, 0, 0}, parent);
    propagate_transforms(world);
    world.destroy(parent);
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(child), translation({1, 0, 0})));
}

TEST_F(ScenePropagation, MutableViewsAndPlainGets) {
    const Entity a = node({0, 0, 0});
    propagate_transforms(world);
    world.get<Transform>(a).translation.x = 3.0f; // get() records no change: not picked up
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(a), glm::mat4(1.0f)));
    world.view<Transform>().each([](Transform& t) { t.translation.y = 1.0f; }); // marks Changed
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(a), translation({3, 1, 0})));
}

TEST_F(ScenePropagation, EntitiesWithoutTransformPassTheMatrixThrough) {
    const Entity root = node({1, 0, 0});
    const Entity group = world.create(); // no Transform
    ASSERT_TRUE(set_parent(world, group, root).ok());
    const Entity leaf = node({0, 1, 0}, group);
    propagate_transforms(world);
    EXPECT_FALSE(world.has<WorldTransform>(group));
    EXPECT_TRUE(near(world_of(leaf), translation({1, 1, 0})));
    world.patch<Transform>(root).translation.x = 2.0f;
    propagate_transforms(world);
    EXPECT_TRUE(near(world_of(leaf), translation({2, 1, 0})));
}

TEST_F(ScenePropagation, RunsInPostUpdateOfASchedule) {
    ink::ecs::Schedule schedule;
    add_transform_system(schedule);
    const Entity mover = node({0, 0, 0});
    const Entity rider = node({0, 1, 0}, mover);
    std::vector<float> seen_x;
    int changed_seen = 0;
    schedule.add_system(ink::ecs::Stage::Update, "move",
                        [mover](World& w) { w.patch<Transform>(mover).translation.x += 1.0f; });
    schedule.add_system(ink::ecs::Stage::RenderPrepare, "draw", [&](World& w) {
        seen_x.push_back(w.get<WorldTransform>(rider).matrix[3].x);
        changed_seen = static_cast<int>(
            w.view<const WorldTransform>(ink::ecs::changed<WorldTransform>).count());
    });
    for (int frame = 0; frame < 3; ++frame) {
        schedule.run_frame(world, 1);
    }
    EXPECT_EQ(seen_x, (std::vector<float>{1.0f, 2.0f, 3.0f}));
    EXPECT_EQ(changed_seen, 2);
    EXPECT_EQ(schedule.order(ink::ecs::Stage::PostUpdate),
              (std::vector<std::string>{std::string(TRANSFORM_SYSTEM)}));
}

} // namespace

namespace {

// Random structural edits and transform changes; after each round every WorldTransform must
// equal the matrix computed directly from the Transform chain.
class SceneRandomEdits : public ScenePropagation, public ::testing::WithParamInterface<unsigned> {};

TEST_P(SceneRandomEdits, MatchDirectRecomputation) {
    std::mt19937 rng(GetParam());
    std::vector<Entity> live;
    const auto any = [&]() {
        return live[std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(rng)];
    };
    const auto random_transform = [&]() {
        std::uniform_real_distribution<float> u(-2.0f, 2.0f);
        return make_transform({u(rng), u(rng), u(rng)}, u(rng), {u(rng), 1.0f, u(rng)},
                              1.0f + 0.2f * u(rng));
    };
    for (int i = 0; i < 50; ++i) {
        const Entity e = world.create();
        world.emplace<Transform>(e, random_transform());
        live.push_back(e);
    }
    std::size_t rebuilds_at_start = 0;
    for (int round = 0; round < 200; ++round) {
        const int edits = std::uniform_int_distribution<int>(1, 8)(rng);
        for (int k = 0; k < edits; ++k) {
            const int op = std::uniform_int_distribution<int>(0, 11)(rng);
            const Entity a = any();
            const Entity b = any();
            switch (op) {
            case 0: { // spawn a root
                const Entity e = world.create();
                world.emplace<Transform>(e, random_transform());
                live.push_back(e);
                break;
            }
            case 1: { // spawn a child
                const Entity e = world.create();
                world.emplace<Transform>(e, random_transform());
                ASSERT_TRUE(set_parent(world, e, a).ok());
                live.push_back(e);
                break;
            }
            case 2: // re-parent (cycles are refused)
                (void)set_parent(world, a, b,
                                 (k % 2) != 0 ? Reparent::KeepWorld : Reparent::KeepLocal);
                break;
            case 3:
                clear_parent(world, a);
                break;
            case 4: // destroy (leaf or not)
                if (live.size() > 10) {
                    world.destroy(a);
                    live.erase(std::find(live.begin(), live.end(), a));
                }
                break;
            case 5: // a pass-through node
                if (world.has<Transform>(a)) {
                    world.remove<Transform>(a);
                } else {
                    world.emplace<Transform>(a, random_transform());
                }
                break;
            case 6:
                world.remove<WorldTransform>(a);
                break;
            case 7: // destroy from inside an iteration (locked pools leave holes)
                if (live.size() > 10) {
                    world.view<const Transform>().each([&](Entity e, const Transform&) {
                        if (e == a) {
                            world.destroy(e);
                        }
                    });
                    if (!world.valid(a)) {
                        live.erase(std::find(live.begin(), live.end(), a));
                    }
                }
                break;
            default:
                if (world.has<Transform>(a)) {
                    world.patch<Transform>(a) = random_transform();
                }
                break;
            }
        }
        propagate_transforms(world);
        if (round == 0) {
            rebuilds_at_start = stats().rebuilds;
        }
        for (Entity e : live) {
            if (world.has<Transform>(e)) {
                ASSERT_TRUE(world.has<WorldTransform>(e)) << "round " << round;
                ASSERT_TRUE(near(world_of(e), compute_world_matrix(world, e), 1e-3f))
                    << "round " << round;
            }
        }
    }
    // Edits are applied in place; rebuilds only compact dead slots now and then.
    EXPECT_LT(stats().rebuilds - rebuilds_at_start, 20u);
}
INSTANTIATE_TEST_SUITE_P(Seeds, SceneRandomEdits, ::testing::Values(1234u, 1u, 2u, 3u, 4u, 5u));

TEST_F(ScenePropagation, SpawningRootsAndDestroyingLeavesNeedNoRebuild) {
    const Entity root = node({0, 0, 0});
    std::vector<Entity> leaves;
    for (int i = 0; i < 10; ++i) {
        leaves.push_back(node({static_cast<float>(i), 0, 0}, root));
    }
    propagate_transforms(world);
    const std::size_t rebuilds = stats().rebuilds;
    for (int frame = 0; frame < 20; ++frame) {
        const Entity bullet = node({0, 0, static_cast<float>(frame)}); // spawn a root
        const Entity attached = node({0, 1, 0}, root);                 // spawn a child
        world.destroy(leaves.front());                                 // destroy a leaf
        leaves.erase(leaves.begin());
        leaves.push_back(attached);
        world.patch<Transform>(root).translation.y = static_cast<float>(frame);
        propagate_transforms(world);
        EXPECT_TRUE(near(world_of(bullet), translation({0, 0, static_cast<float>(frame)})));
        EXPECT_TRUE(near(world_of(attached), translation({0, static_cast<float>(frame) + 1, 0})));
    }
    EXPECT_EQ(stats().rebuilds, rebuilds);
}

} // namespace
