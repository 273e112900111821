// ECS throughput on 1,000,000 entities: creation, iteration, destruction, random add/remove.
// Each benchmark reports items_per_second (entities or operations per second).

#include <ink/ecs/world.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace {

constexpr std::int64_t ENTITIES = 1'000'000;

struct Position {
    float x = 0.0f;
    float y = 0.0f;
    float z = 0.0f;
};
struct Velocity {
    float x = 0.0f;
    float y = 0.0f;
    float z = 0.0f;
};
struct Mass {
    float inverse = 1.0f;
};
struct Tag {
    std::uint32_t value = 0;
};

std::unique_ptr<ink::ecs::World> make_world(std::vector<ink::ecs::Entity>* out = nullptr) {
    auto world = std::make_unique<ink::ecs::World>();
    if (out != nullptr) {
        out->reserve(ENTITIES);
    }
    for (std::int64_t i = 0; i < ENTITIES; ++i) {
        const ink::ecs::Entity e = world->create();
        world->emplace<Position>(e, static_cast<float>(i), 0.0f, 0.0f);
        world->emplace<Velocity>(e, 1.0f, 2.0f, 3.0f);
        if (out != nullptr) {
            out->push_back(e);
        }
    }
    return world;
}

// position += velocity * dt: the work of view_2, view_2_shuffled and baseline_arrays_2.
void integrate(Position& p, const Velocity& v, float dt) {
    p.x += v.x * dt;
    p.y += v.y * dt;
    p.z += v.z * dt;
}

// The timed loop of view_2 and view_2_shuffled.
void run_view_2(benchmark::State& state, ink::ecs::World& world) {
    const float dt = 1.0f / 60.0f;
    for (auto _ : state) {
        world.view<Position, const Velocity>().each(
            [dt](Position& p, const Velocity& v) { integrate(p, v, dt); });
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * ENTITIES);
}

// Create 1M entities with two components each, in a fresh world.
void create_2(benchmark::State& state) {
    for (auto _ : state) {
        state.PauseTiming();
        auto world = std::make_unique<ink::ecs::World>();
        state.ResumeTiming();
        for (std::int64_t i = 0; i < ENTITIES; ++i) {
            const ink::ecs::Entity e = world->create();
            world->emplace<Position>(e, static_cast<float>(i), 0.0f, 0.0f);
            world->emplace<Velocity>(e, 1.0f, 2.0f, 3.0f);
        }
        benchmark::DoNotOptimize(world->size());
        state.PauseTiming();
        world.reset();
        state.ResumeTiming();
    }
    state.SetItemsProcessed(state.iterations() * ENTITIES);
}
BENCHMARK(create_2)->Unit(benchmark::kMillisecond);

// position += velocity * dt over 1M entities (Position is marked Changed, Velocity read-only).
void view_2(benchmark::State& state) {
    run_view_2(state, *make_world());
}
BENCHMARK(view_2)->Unit(benchmark::kMillisecond);

// view_2 with the Velocity pool in random order, so every entity is looked up through the sparse
// array (view_2 itself takes the aligned path: entities got both components in step).
void view_2_shuffled(benchmark::State& state) {
    std::vector<ink::ecs::Entity> entities;
    auto world = make_world(&entities);
    std::shuffle(entities.begin(), entities.end(), std::mt19937(99));
    world->storage<Velocity>().arrange(entities);
    run_view_2(state, *world);
}
BENCHMARK(view_2_shuffled)->Unit(benchmark::kMillisecond);

// Baseline for view_2: the same loop over two plain arrays (no entities, no lookups, no ticks),
// so docs/perf.md can give view_2 as a ratio of what the memory system allows.
void baseline_arrays_2(benchmark::State& state) {
    std::vector<Position> positions(static_cast<std::size_t>(ENTITIES));
    std::vector<Velocity> velocities(static_cast<std::size_t>(ENTITIES),
                                     Velocity{1.0f, 2.0f, 3.0f});
    const float dt = 1.0f / 60.0f;
    for (auto _ : state) {
        for (std::size_t i = 0; i < positions.size(); ++i) {
            integrate(positions[i], velocities[i], dt);
        }
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * ENTITIES);
}
BENCHMARK(baseline_arrays_2)->Unit(benchmark::kMillisecond);

// Three-component view where the third is on every other entity; items are the 500,000 matches.
void view_3_half(benchmark::State& state) {
    std::vector<ink::ecs::Entity> entities;
    auto world = make_world(&entities);
    for (std::size_t i = 0; i < entities.size(); i += 2) {
        world->emplace<Mass>(entities[i], 0.5f);
    }
    const float dt = 1.0f / 60.0f;
    for (auto _ : state) {
        world->view<Position, const Velocity, const Mass>().each(
            [dt](Position& p, const Velocity& v, const Mass& m) {
                const float k = dt * m.inverse;
                p.x += v.x * k;
                p.y += v.y * k;
                p.z += v.z * k;
            });
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(entities.size() / 2));
}
BENCHMARK(view_3_half)->Unit(benchmark::kMillisecond);

// Destroy 1M entities with two components each, in creation order.
void destroy_all(benchmark::State& state) {
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<ink::ecs::Entity> entities;
        auto world = make_world(&entities);
        state.ResumeTiming();
        for (ink::ecs::Entity e : entities) {
            world->destroy(e);
        }
        benchmark::DoNotOptimize(world->size());
        state.PauseTiming();
        world.reset();
        state.ResumeTiming();
    }
    state.SetItemsProcessed(state.iterations() * ENTITIES);
}
BENCHMARK(destroy_all)->Unit(benchmark::kMillisecond);

// 1M random toggles of a component on 1M entities: remove it when present, add it otherwise.
void churn(benchmark::State& state) {
    std::vector<ink::ecs::Entity> entities;
    auto world = make_world(&entities);
    std::mt19937 rng(42);
    std::uniform_int_distribution<std::size_t> pick(0, entities.size() - 1);
    std::vector<std::uint32_t> order(static_cast<std::size_t>(ENTITIES));
    std::generate(order.begin(), order.end(),
                  [&] { return static_cast<std::uint32_t>(pick(rng)); });
    for (auto _ : state) {
        for (std::uint32_t i : order) {
            const ink::ecs::Entity e = entities[i];
            if (!world->remove<Tag>(e)) {
                world->emplace<Tag>(e, i);
            }
        }
        benchmark::DoNotOptimize(world->count<Tag>());
    }
    state.SetItemsProcessed(state.iterations() * ENTITIES);
}
BENCHMARK(churn)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
