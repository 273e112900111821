#include "outline/edge_pass.hpp"
#include "outline/hull_pass.hpp"

#include <ink/styles/outline.hpp>

#include <memory>
#include <string>
#include <vector>

namespace ink::styles {

void add_outline_passes(render::Renderer& renderer) {
    renderer.add_pass(std::make_unique<HullPass>(), "composite");
    // After the composite: the lines go over the finished colour of every style.
    renderer.add_pass(std::make_unique<EdgePass>(), "hud");
}

void set_outlines(ecs::World& world, const std::optional<scene::Outline>& outline) {
    std::vector<ecs::Entity> renderables;
    world.view<const scene::Renderable>().each(
        [&](ecs::Entity e, const scene::Renderable&) { renderables.push_back(e); });
    for (const ecs::Entity e : renderables) {
        if (outline) {
            world.emplace_or_replace<scene::Outline>(e, *outline);
        } else {
            world.remove<scene::Outline>(e);
        }
    }
}

bool parse_outline_method(std::string_view text, std::optional<scene::OutlineMethod>& out) {
    if (text == "none") {
        out.reset();
    } else if (text == "hull") {
        out = scene::OutlineMethod::Hull;
    } else if (text == "edges") {
        out = scene::OutlineMethod::Edges;
    } else if (text == "both") {
        out = scene::OutlineMethod::Both;
    } else {
        return false;
    }
    return true;
}

bool parse_edge_method(std::string_view text, EdgeMethod& out) {
    if (text == "depth-normal") {
        out = EdgeMethod::DepthNormal;
    } else if (text == "colour") {
        out = EdgeMethod::Colour;
    } else {
        return false;
    }
    return true;
}

Result<glm::vec3> parse_hex_color(std::string_view text) {
    std::string_view digits = text;
    if (!digits.empty() && digits.front() == '#') {
        digits.remove_prefix(1);
    }
    const auto bad = [&] {
        return error(ErrorKind::InvalidInput,
                     "must be a colour RRGGBB (six hex digits), got '" + std::string(text) + "'");
    };
    if (digits.size() != 6) {
        return bad();
    }
    glm::vec3 rgb(0.0f);
    for (int c = 0; c < 3; ++c) {
        int v = 0;
        for (int k = 0; k < 2; ++k) {
            const char ch = digits[static_cast<std::size_t>(c * 2 + k)];
            int d = 0;
            if (ch >= '0' && ch <= '9') {
                d = ch - '0';
            } else if (ch >= 'a' && ch <= 'f') {
                d = ch - 'a' + 10;
            } else if (ch >= 'A' && ch <= 'F') {
                d = ch - 'A' + 10;
            } else {
                return bad();
            }
            v = v * 16 + d;
        }
        rgb[c] = static_cast<float>(v) / 255.0f;
    }
    return rgb;
}

} // namespace ink::styles
