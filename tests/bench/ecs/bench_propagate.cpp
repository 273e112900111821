// Transform propagation over 100,000 nodes in a hierarchy 8 levels deep.

#include <ink/ecs/world.hpp>
#include <ink/scene/components.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/scene/transform_system.hpp>

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace {

constexpr std::size_t NODES = 100'000;
constexpr int DEPTH = 8;

struct Scene {
    std::unique_ptr<ink::ecs::World> world = std::make_unique<ink::ecs::World>();
    std::vector<ink::ecs::Entity> roots;
};

// Levels double in size (392, 784, ...); the last takes the remainder up to NODES. Each node's
// parent is a random node of the level above, so sibling order is not storage order.
Scene make_scene() {
    Scene scene;
    ink::ecs::World& world = *scene.world;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> offset(-1.0f, 1.0f);
    std::vector<std::size_t> sizes(DEPTH);
    std::size_t total = 0;
    const std::size_t first = NODES / ((1u << DEPTH) - 1);
    for (int level = 0; level < DEPTH - 1; ++level) {
        sizes[level] = first << level;
        total += sizes[level];
    }
    sizes[DEPTH - 1] = NODES - total;
    std::vector<ink::ecs::Entity> above;
    for (int level = 0; level < DEPTH; ++level) {
        std::vector<ink::ecs::Entity> current;
        std::uniform_int_distribution<std::size_t> pick(0, above.empty() ? 0 : above.size() - 1);
        for (std::size_t i = 0; i < sizes[level]; ++i) {
            const ink::ecs::Entity e = world.create();
            ink::scene::Transform t;
            t.translation = {offset(rng), offset(rng), offset(rng)};
            t.rotation = glm::angleAxis(offset(rng), glm::normalize(glm::vec3(1.0f, 2.0f, 3.0f)));
            t.scale = glm::vec3(1.0f + 0.1f * offset(rng));
            world.emplace<ink::scene::Transform>(e, t);
            if (!above.empty()) {
                (void)ink::scene::set_parent(world, e, above[pick(rng)]);
            }
            current.push_back(e);
        }
        if (level == 0) {
            scene.roots = current;
        }
        above = std::move(current);
    }
    ink::scene::propagate_transforms(world);
    return scene;
}

// Every root moves each frame, so all 100,000 world matrices are recomputed.
void propagate_100k_depth8(benchmark::State& state) {
    Scene scene = make_scene();
    ink::ecs::World& world = *scene.world;
    float angle = 0.0f;
    for (auto _ : state) {
        angle += 0.01f;
        for (ink::ecs::Entity root : scene.roots) {
            world.patch<ink::scene::Transform>(root).rotation =
                glm::angleAxis(angle, glm::vec3(0.0f, 1.0f, 0.0f));
        }
        ink::scene::propagate_transforms(world);
        benchmark::DoNotOptimize(world.resource<ink::scene::TransformPropagation>().updated);
    }
    if (world.resource<ink::scene::TransformPropagation>().updated != NODES) {
        state.SkipWithError("propagation did not update every node");
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(NODES));
}
BENCHMARK(propagate_100k_depth8)->Unit(benchmark::kMicrosecond);

// Nothing moves: the cost of finding out that every subtree can be skipped.
void propagate_100k_depth8_static(benchmark::State& state) {
    Scene scene = make_scene();
    ink::ecs::World& world = *scene.world;
    for (auto _ : state) {
        ink::scene::propagate_transforms(world);
        benchmark::DoNotOptimize(world.resource<ink::scene::TransformPropagation>().updated);
    }
    if (world.resource<ink::scene::TransformPropagation>().updated != 0) {
        state.SkipWithError("propagation visited unchanged nodes");
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(NODES));
}
BENCHMARK(propagate_100k_depth8_static)->Unit(benchmark::kMicrosecond);

} // namespace
