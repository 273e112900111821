#pragma once
// Input state for one frame, filled by the window (or left empty headless).

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace ink::platform {

/// Keys the framework and the sample game use.
enum class Key : std::uint8_t {
    W,
    A,
    S,
    D,
    Q,
    E,
    Space,
    LeftShift,
    Escape,
    F1,
    F2,
    F3,
    Tab,
    Up,
    Down,
    Left,
    Right,
    Num1,
    Num2,
    Num3,
    Num4,
    Num5,
    Num6,
    Num7,
    Num8,
    Num9,
    Num0,
    H,
    O,
    MouseLeft, ///< the left mouse button
    Count
};

/// Keyboard and mouse state; `pressed` is true only in the frame a key went down.
struct InputState {
    std::array<bool, static_cast<std::size_t>(Key::Count)> down{};
    std::array<bool, static_cast<std::size_t>(Key::Count)> pressed{};
    glm::vec2 mouse_delta{0.0f};
    bool mouse_captured = false;
    bool quit_requested = false;

    [[nodiscard]] bool is_down(Key k) const { return down[static_cast<std::size_t>(k)]; }
    [[nodiscard]] bool was_pressed(Key k) const { return pressed[static_cast<std::size_t>(k)]; }
};

} // namespace ink::platform
