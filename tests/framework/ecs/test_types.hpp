#pragma once
// Small components shared by the ECS tests.

#include <cstdint>
#include <memory>
#include <string>

namespace ink::ecs::test {

struct Position {
    float x = 0.0f;
    float y = 0.0f;
};
struct Velocity {
    float dx = 0.0f;
    float dy = 0.0f;
};
struct Health {
    int value = 100;
};
struct Frozen {};
struct Label {
    std::string text; ///< non-trivial: exercises real moves and destructors under ASan
};
struct Owned {
    std::unique_ptr<int> value; ///< move-only
};

} // namespace ink::ecs::test
