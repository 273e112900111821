#pragma once
// Stroke styles of a Tonal Art Map and the candidate distributions that describe them.

#include <cstdint>
#include <optional>
#include <string_view>

namespace ink::tam {

/// The look of a TAM: pen hatching, hatching with a cross direction, dots, soft grey blobs.
enum class Style { Hatch, Crosshatch, Stipple, Splotch };

/// Stroke selection order (see docs/tam.md): Forward is Praun et al.'s (coarse and light
/// first); Reverse picks every stroke on the finest, darkest image and extracts nested subsets.
enum class Order { Forward, Reverse };

/// The geometric primitive a style draws.
enum class Shape : std::uint8_t {
    Line, ///< a tapered segment with round caps
    Dot,  ///< a disc
    Blob, ///< a soft ellipse with a smooth falloff
};

/// How a stroke's width follows the resolution level.
enum class WidthScaling : std::uint8_t {
    Pixels,  ///< width constant in pixels at every level (Praun et al.); length scales
    Texture, ///< the whole stroke scales with the level (soft blobs read as area, not line)
};

/// Candidate distribution for one style. Lengths are fractions of the texture side; widths are
/// pixels (WidthScaling::Pixels) or fractions of the side (WidthScaling::Texture).
struct StyleParams {
    Shape shape = Shape::Line;                   ///< primitive
    WidthScaling scaling = WidthScaling::Pixels; ///< width versus level
    double direction = 0.0;                      ///< hatch direction, radians (0 = along x)
    double angle_jitter = 0.0;                   ///< uniform jitter around it, +- radians
    double cross_direction = 0.0;                ///< direction of the cross-hatch family
    int cross_start_tone = -1;                   ///< first tone with cross strokes; -1 = none
    double length_min = 0.0;                     ///< shortest stroke (fraction of the side)
    double length_max = 0.0;                     ///< longest stroke
    double width_min = 1.0;                      ///< thinnest stroke
    double width_max = 1.0;                      ///< widest stroke
    double taper_max = 0.0;                      ///< end width = (1 - taper) * width, taper <= this
    double ink_min = 1.0;                        ///< lightest peak ink (pen pressure)
    double ink_max = 1.0;                        ///< darkest peak ink
};

/// The default candidate distribution of a style for a TAM with `tones` tones.
StyleParams style_params(Style style, int tones);

/// "hatch", "crosshatch", "stipple", "splotch".
std::string_view to_string(Style style);
/// "forward", "reverse".
std::string_view to_string(Order order);
/// Parses a style name; nullopt when unknown.
std::optional<Style> parse_style(std::string_view name);
/// Parses an order name; nullopt when unknown.
std::optional<Order> parse_order(std::string_view name);

} // namespace ink::tam
