#pragma once
// Outlines as a plugin: the inverted-hull pass ("hull", after the scene) and the image-space edge
// pass ("edges", after the composite, before the HUD), each drawing the objects whose
// scene::Outline asks for it. `app.add_plugin(ink::styles::OutlinePlugin{})`; BuiltinStyles adds
// it. See docs/outlines.md.

#include <ink/core/result.hpp>
#include <ink/ecs/world.hpp>
#include <ink/render/renderer.hpp>
#include <ink/scene/components.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string_view>

namespace ink::styles {

/// How the edge pass finds lines (one method per frame, for every object that asks for edges).
enum class EdgeMethod : std::uint8_t {
    DepthNormal, ///< plane-distance depth test and crease angle on the scene's normal target
    Colour,      ///< Sobel on the colour image (the paper's first method, for comparison)
};

/// World resource the edge pass reads each frame; absent means these defaults.
struct EdgeSettings {
    EdgeMethod method = EdgeMethod::DepthNormal;
    /// Depth edge: a neighbour's distance from the pixel's tangent plane (and the pixel's from
    /// the neighbour's) over the view depth exceeds this.
    float depth_threshold = 0.02f;
    float crease_degrees = 40.0f;  ///< crease: the normals of two pixels differ by more
    float colour_threshold = 0.1f; ///< colour: Sobel magnitude of luminance (a full step is 1)
};

/// Widest edge line in pixels; wider ones are drawn at this width (the pass's tap radius).
inline constexpr float MAX_EDGE_WIDTH = 8.0f;

/// Adds the "hull" pass before the composite and the "edges" pass before the HUD.
void add_outline_passes(render::Renderer& renderer);

/// The plugin: `app.add_plugin(styles::OutlinePlugin{})`.
struct OutlinePlugin {
    template <class App>
    void build(App& app) {
        add_outline_passes(app.renderer());
    }
};

/// Gives every renderable `outline`, or removes their Outline when it is nullopt (what the
/// tools' --outline does).
void set_outlines(ecs::World& world, const std::optional<scene::Outline>& outline);

/// "none" (nullopt), "hull", "edges" or "both"; false for anything else.
bool parse_outline_method(std::string_view text, std::optional<scene::OutlineMethod>& out);
/// "depth-normal" or "colour"; false for anything else.
bool parse_edge_method(std::string_view text, EdgeMethod& out);
/// "RRGGBB" (or "#RRGGBB") as a display-referred colour in [0, 1].
Result<glm::vec3> parse_hex_color(std::string_view text);

} // namespace ink::styles
