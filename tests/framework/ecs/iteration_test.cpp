// Structural changes during view iteration (the rules in view.hpp and docs/ecs.md).

#include "test_types.hpp"

#include <ink/ecs/world.hpp>

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace {

using ink::ecs::Entity;
using ink::ecs::World;
using namespace ink::ecs::test;

struct EcsIteration : ::testing::Test {
    void make(int n, bool with_velocity = true) {
        for (int i = 0; i < n; ++i) {
            const Entity x = world.create();
            world.emplace<Position>(x, static_cast<float>(i), 0.0f);
            world.emplace<Label>(x, "entity " + std::to_string(i));
            if (with_velocity) {
                world.emplace<Velocity>(x);
            }
            e.push_back(x);
        }
    }
    void expect_compact() {
        const auto* pool = std::as_const(world).storage<Position>();
        EXPECT_EQ(pool->dense_size(), pool->size());
        EXPECT_FALSE(pool->locked());
        for (std::size_t i = 0; i < pool->dense_size(); ++i) {
            EXPECT_FALSE(pool->dense_at(i).is_null());
            EXPECT_EQ(world.get<Position>(pool->dense_at(i)).x, pool->at(i).x);
        }
    }
    World world;
    std::vector<Entity> e;
    std::map<Entity, int> visits;
};

TEST_F(EcsIteration, RemovingTheCurrentEntitysComponentVisitsEveryOtherOnce) {
    make(3000); // several pages
    world.view<Position, Label>().each([&](Entity x, Position& p, Label& label) {
        ++visits[x];
        EXPECT_EQ(label.text, "entity " + std::to_string(static_cast<int>(p.x)));
        if (static_cast<int>(p.x) % 3 == 0) {
            world.remove<Position>(x);
            EXPECT_FALSE(world.has<Position>(x)); // immediate
        }
    });
    EXPECT_EQ(visits.size(), 3000u);
    for (const auto& [x, n] : visits) {
        EXPECT_EQ(n, 1);
    }
    EXPECT_EQ(world.count<Position>(), 2000u);
    expect_compact(); // holes filled when the iteration ended
    for (int i = 0; i < 3000; ++i) {
        ASSERT_EQ(world.has<Position>(e[i]), i % 3 != 0);
        if (i % 3 != 0) {
            ASSERT_FLOAT_EQ(world.get<Position>(e[i]).x, static_cast<float>(i));
        }
    }
}

TEST_F(EcsIteration, RemovingAnotherComponentOfTheCurrentEntity) {
    make(100);
    world.view<Position, Velocity, Label>().each([&](Entity x, Position&, Velocity&, Label&) {
        ++visits[x];
        world.remove<Label>(x); // Label is not the driving pool here (all equal: Position drives)
        world.remove<Velocity>(x);
    });
    EXPECT_EQ(visits.size(), 100u);
    EXPECT_EQ(world.count<Label>(), 0u);
    EXPECT_EQ(world.count<Velocity>(), 0u);
    EXPECT_EQ(world.count<Position>(), 100u);
}

TEST_F(EcsIteration, RemovingOtherEntitiesSkipsTheUnvisitedAndNeverRepeats) {
    make(2000);
    // Packed order is creation order: entity i is at position i. Visiting i removes i+1 (not
    // yet visited) and i-1 (already visited).
    world.view<Position>().each([&](Entity x, Position& p) {
        ++visits[x];
        const int i = static_cast<int>(p.x);
        if (i % 4 == 0 && i + 1 < 2000) {
            world.remove<Position>(e[i + 1]);
        }
        if (i % 4 == 2) {
            world.remove<Position>(e[i - 1]); // already removed: false, no effect
            world.remove<Position>(e[i - 2]);
        }
    });
    for (int i = 0; i < 2000; ++i) {
        const int expected = i % 4 == 1 ? 0 : 1; // i+1 of a multiple of 4 is never reached
        ASSERT_EQ(visits[e[i]], expected) << i;
    }
    for (int i = 0; i < 2000; ++i) {
        const bool removed = i % 4 == 0 || i % 4 == 1;
        ASSERT_EQ(world.has<Position>(e[i]), !removed) << i;
    }
    expect_compact();
}

TEST_F(EcsIteration, DestroyingTheCurrentAndOtherEntities) {
    make(1000);
    world.view<Position, Velocity>().each([&](Entity x, Position& p, Velocity&) {
        ++visits[x];
        const int i = static_cast<int>(p.x);
        if (i % 2 == 0) {
            world.destroy(x);
            EXPECT_FALSE(world.valid(x));
            if (i + 1 < 1000 && i % 10 == 0) {
                world.destroy(e[i + 1]); // an unvisited one
            }
        }
    });
    for (int i = 0; i < 1000; ++i) {
        const bool skipped = i % 10 == 1;
        ASSERT_EQ(visits.count(e[i]) ? visits[e[i]] : 0, skipped ? 0 : 1) << i;
        const bool destroyed = i % 2 == 0 || skipped;
        ASSERT_EQ(world.valid(e[i]), !destroyed) << i;
    }
    EXPECT_EQ(world.size(), 400u);
    EXPECT_EQ(world.count<Label>(), 400u);
    expect_compact();
}

TEST_F(EcsIteration, AddingToTheDrivingPoolIsNotVisitedAndReferencesStayValid) {
    make(10);
    int created = 0;
    world.view<Position>().each([&](Entity x, Position& p) {
        ++visits[x];
        const Position* before = &p;
        for (int k = 0; k < 300; ++k) { // 3000 additions: new pages, no moves
            const Entity fresh = world.create();
            world.emplace<Position>(fresh, -1.0f, 0.0f);
            ++created;
        }
        EXPECT_EQ(before, &world.get<Position>(x));
        p.y = 1.0f; // still the right object
    });
    EXPECT_EQ(visits.size(), 10u);
    EXPECT_EQ(world.count<Position>(), 10u + static_cast<std::size_t>(created));
    for (Entity x : e) {
        EXPECT_FLOAT_EQ(world.get<Position>(x).y, 1.0f);
    }
}

TEST_F(EcsIteration, AddingAMissingComponentToAnUnvisitedEntityMakesItMatchWhenReached) {
    make(10, false); // Position + Label, no Velocity
    for (int i = 0; i < 4; ++i) {
        world.emplace<Velocity>(e[i]); // Velocity (4) drives over Position (10)
    }
    world.emplace<Health>(e[9]); // not in the view; just a marker
    world.view<Velocity, Position>().each([&](Entity x, Velocity&, Position& p) {
        ++visits[x];
        if (p.x == 0.0f) {
            world.remove<Position>(e[3]);  // unvisited: stops matching, not visited
            world.emplace<Velocity>(e[8]); // appended to the driving pool: not visited
        }
    });
    EXPECT_EQ(visits.size(), 3u);
    EXPECT_EQ(visits.count(e[3]), 0u);
    EXPECT_EQ(visits.count(e[8]), 0u);

    // Velocity drives again; e[1] gains Position before it is reached, so it is visited.
    visits.clear();
    world.remove<Position>(e[1]);
    world.view<Velocity, Position>().each([&](Entity x, Velocity&, Position&) {
        ++visits[x];
        if (x == e[0]) {
            world.emplace<Position>(e[1], 1.0f, 0.0f);
        }
    });
    EXPECT_EQ(visits.count(e[1]), 1u);
    EXPECT_EQ(visits.count(e[8]), 1u);
}

TEST_F(EcsIteration, RemovedAndReaddedDuringIterationIsVisitedAtMostOnce) {
    make(50);
    world.view<Position>().each([&](Entity x, Position&) {
        ++visits[x];
        world.remove<Position>(x);
        world.emplace<Position>(x, 7.0f, 7.0f); // appended: beyond the iteration's end
        if (x != e[49]) {
            world.remove<Position>(e[49]); // re-added below when visited? never: it is gone
            world.emplace<Position>(e[49], 8.0f, 8.0f);
        }
    });
    for (Entity x : e) {
        EXPECT_EQ(visits[x], x == e[49] ? 0 : 1);
        EXPECT_TRUE(world.has<Position>(x));
    }
    expect_compact();
}

TEST_F(EcsIteration, NestedViewsCompactOnlyWhenTheOutermostEnds) {
    make(20);
    int inner_runs = 0;
    world.view<Position>().each([&](Entity x, Position& p) {
        ++visits[x];
        if (p.x == 0.0f) {
            world.view<Position, Velocity>().each([&](Entity y, Position& q, Velocity&) {
                ++inner_runs;
                if (static_cast<int>(q.x) % 2 == 1) {
                    world.remove<Position>(y);
                }
            });
            EXPECT_TRUE(std::as_const(world).storage<Position>()->locked());
            EXPECT_EQ(std::as_const(world).storage<Position>()->dense_size(), 20u);
        }
    });
    EXPECT_EQ(inner_runs, 20);
    EXPECT_EQ(visits.size(), 10u); // the odd ones were removed before the outer loop reached them
    EXPECT_EQ(world.count<Position>(), 10u);
    expect_compact();
}

TEST_F(EcsIteration, ClearingEverythingFromInsideAView) {
    make(500);
    int n = 0;
    world.view<Position, Label>().each([&](Entity, Position&, Label&) {
        ++n;
        world.clear();
    });
    EXPECT_EQ(n, 1);
    EXPECT_EQ(world.size(), 0u);
    EXPECT_EQ(world.count<Position>(), 0u);
    expect_compact();
}

} // namespace
