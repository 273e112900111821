// The crosshair's pick: the smallest box holding the first surface the view ray meets, nothing
// behind a wall, boxes under rotation and scale, and misses.
#include "pick.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace ink;
using namespace ink::game;

ecs::Entity entity(std::uint32_t index) {
    return ecs::Entity::make(index, 0);
}

// A unit cube mesh (-0.5 .. 0.5) placed by `world`.
PickBox cube(std::uint32_t index, const glm::mat4& world) {
    return {entity(index), world, glm::vec3(-0.5f), glm::vec3(0.5f)};
}

glm::mat4 at(const glm::vec3& p, const glm::vec3& size = glm::vec3(1.0f)) {
    return glm::scale(glm::translate(glm::mat4(1.0f), p), size);
}

TEST(Pick, TheCrateOnTheGroundIsTheCrate) {
    // Ground 40 x 1 x 40 with its top at y = 0; a crate on it, 5 m ahead; the eye at 1.6 m.
    const std::vector<PickBox> boxes = {cube(1, at({0, -0.5f, 0}, {40, 1, 40})),
                                        cube(2, at({0, 0.5f, -5}))};
    PickRay ray;
    ray.origin = {0, 1.6f, 0};
    ray.direction = glm::normalize(glm::vec3(0, -1.1f, -4.5f)); // the crate's front face
    ray.surface = -4.5f / ray.direction.z;                      // at z = -4.5, y = 0.5
    EXPECT_EQ(pick(boxes, ray), entity(2));
    // Looking down at the ground next to it: the ground.
    ray.direction = glm::normalize(glm::vec3(1, -1.6f, 0));
    ray.surface = glm::length(glm::vec3(1, -1.6f, 0));
    EXPECT_EQ(pick(boxes, ray), entity(1));
}

TEST(Pick, NothingBehindTheFirstSurface) {
    // A wall 3 m ahead (its front face at 2.9 m) hides a crate 6 m ahead.
    const std::vector<PickBox> boxes = {cube(1, at({0, 1, -3}, {10, 4, 0.2f})),
                                        cube(2, at({0, 0.5f, -6}))};
    PickRay ray;
    ray.origin = {0, 0.5f, 0};
    ray.surface = 2.9f;
    EXPECT_EQ(pick(boxes, ray), entity(1));
    ray.max_distance = 2.0f;
    ray.surface.reset();
    EXPECT_EQ(pick(boxes, ray), std::nullopt) << "beyond the pick distance";
}

TEST(Pick, WithoutASurfaceTheNearestBoxWins) {
    const std::vector<PickBox> boxes = {cube(1, at({0, 0, -8})), cube(2, at({0, 0, -4})),
                                        cube(3, at({5, 0, -2}))};
    PickRay ray;
    EXPECT_EQ(pick(boxes, ray), entity(2));
    ray.direction = {0, 1, 0};
    EXPECT_EQ(pick(boxes, ray), std::nullopt) << "a miss";
}

TEST(Pick, RotatedAndScaledBoxesAndDegenerateOnes) {
    // A thin plank turned 90 degrees about y lies across the view ray only once turned.
    const glm::mat4 plank = glm::rotate(at({0, 0, -4}), glm::radians(90.0f), glm::vec3(0, 1, 0)) *
                            glm::scale(glm::mat4(1.0f), glm::vec3(0.1f, 1, 4));
    PickRay ray;
    ray.origin = {1.5f, 0, 0};
    EXPECT_EQ(pick(std::vector<PickBox>{cube(1, plank)}, ray), entity(1));
    const glm::mat4 unturned = at({0, 0, -4}, {0.1f, 1, 4});
    EXPECT_EQ(pick(std::vector<PickBox>{cube(1, unturned)}, ray), std::nullopt);
    // A box flattened to nothing is never picked (and does not divide by zero).
    EXPECT_EQ(pick(std::vector<PickBox>{cube(1, at({0, 0, -4}, {1, 0, 1}))}, PickRay{}),
              std::nullopt);
}

TEST(Pick, AnEyeInsideABigBoxStillPicksWhatItLooksAt) {
    // The courtyard's walls as one mesh: its box holds the eye and everything else.
    const std::vector<PickBox> boxes = {cube(1, at({0, 2, 0}, {30, 6, 30})),
                                        cube(2, at({0, 0.5f, -5}))};
    PickRay ray;
    ray.origin = {0, 0.5f, 0};
    ray.surface = 4.5f;
    EXPECT_EQ(pick(boxes, ray), entity(2));
    ray.direction = {0, 0, 1};
    ray.surface = 15.0f; // the back wall
    EXPECT_EQ(pick(boxes, ray), entity(1));
}

} // namespace
