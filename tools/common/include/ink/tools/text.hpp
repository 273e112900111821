#pragma once
// Text on CPU images (labels on contact sheets and tool output): Dear ImGui's built-in bitmap
// font (ProggyClean, 13 px, ASCII), rasterised once and blitted with nearest-neighbour scaling,
// so labels stay crisp at any integer scale. Only ImGui's core font atlas is used (no context,
// no backend).

#include <ink/gpu/readback.hpp>

#include <array>
#include <cstdint>
#include <string_view>

namespace ink::tools {

/// An 8-bit colour, red, green, blue.
using Rgb8 = std::array<std::uint8_t, 3>;

/// Width in pixels of `text` drawn at `scale` (>= 1); characters outside ASCII use '?'.
int text_width(std::string_view text, int scale = 1);

/// Height in pixels of one line of text at `scale` (>= 1).
int text_height(int scale = 1);

/// Draws `text` into an 8-bit RGBA/BGRA image with its top-left corner at (x, y), blending the
/// glyph coverage over what is there; pixels outside the image are clipped.
void draw_text(gpu::HostImage& image, int x, int y, std::string_view text, Rgb8 color,
               int scale = 1);

} // namespace ink::tools
