#pragma once
// The style system (render_prepare): reads WorldTransform + Renderable (+ Style, + Outline) from
// the world, resolves each object's PipelineKey and writes the frame's sorted draw list, the
// view and the lights into the FrameScene resource. The renderer reads that, never the registry.

#include <ink/ecs/world.hpp>
#include <ink/render/draw_list.hpp>
#include <ink/render/gpu_types.hpp>
#include <ink/render/pipeline_key.hpp>
#include <ink/scene/components.hpp>

#include <optional>
#include <string_view>
#include <vector>

namespace ink::render {

class Renderer;

/// World resource: the frame as data, written by prepare_frame().
struct FrameScene {
    DrawList draws;
    RenderView view;
    std::vector<GpuLight> lights;
    float aspect = 16.0f / 9.0f; ///< render target aspect, set by the app before render_prepare
    bool from_camera = false;    ///< false: no active Camera, the view frames the scene bounds
    std::uint32_t culled = 0;    ///< objects outside the view this frame
    glm::vec3 bounds_min{0.0f};  ///< world bounds of every visible renderable
    glm::vec3 bounds_max{0.0f};
    float default_falloff_k = 10000.0f; ///< k of the default lights (used when no Light exists)
};

/// World resource naming the renderer the style system reads mesh and material facts from.
struct RendererRef {
    Renderer* renderer = nullptr;
};

/// The pipeline key of one object (pure; also used to prewarm at load).
PipelineKey resolve_key(const scene::Style& style, const Renderer& renderer,
                        const scene::Renderable& renderable, const glm::mat4& world);

/// Fills FrameScene from the world (the render_prepare system). Needs the RendererRef and
/// FrameScene resources.
void prepare_frame(ecs::World& world);

/// Every pipeline key the world's renderables use now (for StyleLibrary::prewarm).
std::vector<PipelineKey> collect_keys(ecs::World& world);

/// Lights that show a scene with no Light entities: a key light up and to the left of the
/// camera and a dim fill, scaled to the bounds (k is the DFO constant).
std::vector<GpuLight> default_lights(const glm::vec3& lo, const glm::vec3& hi,
                                     float falloff_k = 10000.0f);

/// A scene Light on an entity with world matrix `world` as the shaders read it.
GpuLight to_gpu_light(const scene::Light& light, const glm::mat4& world);

} // namespace ink::render
