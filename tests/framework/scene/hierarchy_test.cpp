#include "scene_test_util.hpp"

#include <ink/scene/hierarchy.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::World;
using namespace ink::scene;
using ink::scene::test::make_transform;
using ink::scene::test::near;

std::vector<Entity> kids(const World& w, Entity e) {
    const Children* c = w.try_get<Children>(e);
    return c != nullptr ? c->entities : std::vector<Entity>{};
}

struct SceneHierarchy : ::testing::Test {
    Entity node(glm::vec3 t = glm::vec3(0.0f)) {
        const Entity e = world.create();
        world.emplace<Transform>(e, make_transform(t));
        return e;
    }
    World world;
};

TEST_F(SceneHierarchy, SetParentLinksBothSides) {
    const Entity a = node();
    const Entity b = node();
    const Entity c = node();
    ASSERT_TRUE(set_parent(world, b, a).ok());
    ASSERT_TRUE(set_parent(world, c, a).ok());
    EXPECT_EQ(parent_of(world, b), a);
    EXPECT_EQ(parent_of(world, a), ink::ecs::NULL_ENTITY);
    EXPECT_EQ(kids(world, a), (std::vector<Entity>{b, c}));
    EXPECT_TRUE(is_ancestor(world, a, c));
    EXPECT_FALSE(is_ancestor(world, c, a));
    ASSERT_TRUE(set_parent(world, c, b).ok()); // re-parent: moves between the lists
    EXPECT_EQ(kids(world, a), (std::vector<Entity>{b}));
    EXPECT_EQ(kids(world, b), (std::vector<Entity>{c}));
    EXPECT_TRUE(is_ancestor(world, a, c));
    ASSERT_TRUE(set_parent(world, c, b).ok()); // same parent: no-op, no duplicate
    EXPECT_EQ(kids(world, b), (std::vector<Entity>{c}));
    clear_parent(world, c);
    EXPECT_FALSE(world.has<Parent>(c));
    EXPECT_TRUE(kids(world, b).empty());
}

TEST_F(SceneHierarchy, SubtreeListsParentsBeforeChildrenInAttachmentOrder) {
    const Entity root = node();
    const Entity a = node();
    const Entity b = node();
    const Entity c = node();
    const Entity other = node();
    ASSERT_TRUE(set_parent(world, a, root).ok());
    ASSERT_TRUE(set_parent(world, b, root).ok());
    ASSERT_TRUE(set_parent(world, c, a).ok());
    EXPECT_EQ(subtree(world, root), (std::vector<Entity>{root, a, c, b}));
    EXPECT_EQ(subtree(world, other), (std::vector<Entity>{other}));
    world.destroy(other);
    EXPECT_TRUE(subtree(world, other).empty());
}

TEST_F(SceneHierarchy, CyclesAreRejectedAndNothingChanges) {
    const Entity a = node();
    const Entity b = node();
    const Entity c = node();
    ASSERT_TRUE(set_parent(world, b, a).ok());
    ASSERT_TRUE(set_parent(world, c, b).ok());
    const auto cycle = set_parent(world, a, c);
    ASSERT_FALSE(cycle.ok());
    EXPECT_EQ(cycle.error().kind, ink::ErrorKind::InvalidInput);
    EXPECT_NE(cycle.error().message.find("cycle"), std::string::npos);
    EXPECT_FALSE(set_parent(world, a, b).ok()); // direct child too
    const auto self = set_parent(world, b, b);
    ASSERT_FALSE(self.ok());
    EXPECT_NE(self.error().message.find("own parent"), std::string::npos);
    EXPECT_EQ(parent_of(world, a), ink::ecs::NULL_ENTITY);
    EXPECT_EQ(parent_of(world, b), a);
    EXPECT_EQ(parent_of(world, c), b);
    EXPECT_EQ(kids(world, c), std::vector<Entity>{});
}

TEST_F(SceneHierarchy, StaleEntitiesAreRejected) {
    const Entity a = node();
    const Entity gone = node();
    world.destroy(gone);
    EXPECT_FALSE(set_parent(world, a, gone).ok());
    EXPECT_FALSE(set_parent(world, gone, a).ok());
    EXPECT_FALSE(set_parent(world, a, ink::ecs::NULL_ENTITY).ok());
}

TEST_F(SceneHierarchy, DestroyingAParentOrphansItsChildren) {
    const Entity root = node();
    const Entity mid = node();
    const Entity leaf = node();
    ASSERT_TRUE(set_parent(world, mid, root).ok());
    ASSERT_TRUE(set_parent(world, leaf, mid).ok());
    world.destroy(mid);
    EXPECT_TRUE(world.valid(leaf));
    EXPECT_FALSE(world.has<Parent>(leaf));
    EXPECT_TRUE(kids(world, root).empty()); // mid's Parent hook unlinked it from root
}

TEST_F(SceneHierarchy, DestroyRecursiveRemovesTheSubtree) {
    const Entity root = node();
    const Entity other = node();
    std::vector<Entity> sub;
    for (int i = 0; i < 3; ++i) {
        sub.push_back(node());
        ASSERT_TRUE(set_parent(world, sub.back(), root).ok());
        for (int j = 0; j < 3; ++j) {
            const Entity leaf = node();
            ASSERT_TRUE(set_parent(world, leaf, sub.back()).ok());
            sub.push_back(leaf);
        }
    }
    destroy_recursive(world, root);
    EXPECT_FALSE(world.valid(root));
    for (Entity e : sub) {
        EXPECT_FALSE(world.valid(e));
    }
    EXPECT_EQ(world.size(), 1u);
    EXPECT_TRUE(world.valid(other));
    EXPECT_EQ(world.count<Parent>(), 0u);
}

TEST_F(SceneHierarchy, ComputeWorldMatrixAndDecomposeRoundTrip) {
    const Entity a = world.create();
    world.emplace<Transform>(a, make_transform({1, 2, 3}, 0.5f, {0, 1, 0}, 2.0f));
    const Entity b = world.create();
    world.emplace<Transform>(b, make_transform({0, 1, 0}, 1.0f, {1, 0, 0}, 0.5f));
    ASSERT_TRUE(set_parent(world, b, a).ok());
    const glm::mat4 expected =
        local_matrix(world.get<Transform>(a)) * local_matrix(world.get<Transform>(b));
    EXPECT_TRUE(near(compute_world_matrix(world, b), expected));
    const glm::mat4 by_glm = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)) *
                             glm::rotate(glm::mat4(1.0f), 0.5f, glm::vec3(0, 1, 0)) *
                             glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
    EXPECT_TRUE(near(local_matrix(world.get<Transform>(a)), by_glm));
    const Transform back = decompose(expected);
    EXPECT_TRUE(near(local_matrix(back), expected));
    Transform mirrored = make_transform({0, 0, 0}, 0.3f);
    mirrored.scale = {-1.0f, 2.0f, 3.0f};
    EXPECT_TRUE(near(local_matrix(decompose(local_matrix(mirrored))), local_matrix(mirrored)));
}

} // namespace
