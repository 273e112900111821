#include <ink/tam/style.hpp>

#include <numbers>

namespace ink::tam {

StyleParams style_params(Style style, int tones) {
    constexpr double DEG = std::numbers::pi / 180.0;
    StyleParams p;
    switch (style) {
    case Style::Hatch:
    case Style::Crosshatch:
        p.shape = Shape::Line;
        p.scaling = WidthScaling::Pixels;
        // Slightly off horizontal, as a right hand draws; the cross family slightly off vertical.
        p.direction = -8.0 * DEG;
        p.angle_jitter = 6.0 * DEG;
        p.cross_direction = 82.0 * DEG;
        // The cross direction starts half-way through the tones, as in the paper's darker tones.
        p.cross_start_tone = style == Style::Crosshatch ? tones / 2 : -1;
        p.length_min = 0.25;
        p.length_max = 0.6;
        p.width_min = 1.0;
        p.width_max = 2.0;
        p.taper_max = 0.7;
        p.ink_min = 0.8;
        p.ink_max = 1.0;
        break;
    case Style::Stipple:
        p.shape = Shape::Dot;
        p.scaling = WidthScaling::Pixels;
        p.width_min = 2.0; // dot diameter, pixels
        p.width_max = 3.2;
        p.ink_min = 0.85;
        p.ink_max = 1.0;
        break;
    case Style::Splotch:
        p.shape = Shape::Blob;
        p.scaling = WidthScaling::Texture;
        p.angle_jitter = std::numbers::pi; // any orientation
        p.length_min = 0.08;               // major axis, fraction of the side
        p.length_max = 0.16;
        p.width_min = 0.05; // minor axis
        p.width_max = 0.1;
        p.ink_min = 0.25;
        p.ink_max = 0.5;
        break;
    }
    return p;
}

std::string_view to_string(Style style) {
    switch (style) {
    case Style::Hatch:
        return "hatch";
    case Style::Crosshatch:
        return "crosshatch";
    case Style::Stipple:
        return "stipple";
    case Style::Splotch:
        return "splotch";
    }
    return "hatch";
}

std::string_view to_string(Order order) {
    return order == Order::Forward ? "forward" : "reverse";
}

std::optional<Style> parse_style(std::string_view name) {
    for (Style s : {Style::Hatch, Style::Crosshatch, Style::Stipple, Style::Splotch}) {
        if (to_string(s) == name) {
            return s;
        }
    }
    return std::nullopt;
}

std::optional<Order> parse_order(std::string_view name) {
    for (Order o : {Order::Forward, Order::Reverse}) {
        if (to_string(o) == name) {
            return o;
        }
    }
    return std::nullopt;
}

} // namespace ink::tam
