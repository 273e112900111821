#pragma once
// The style system (render_prepare): reads WorldTransform + Renderable (+ Style, + Outline) from
// the world, asks each object's style for its key bits and per-object data, and writes the
// frame's sorted draw list, the view and the lights into the FrameScene resource; then the
// renderer plans the frame (which passes run, which targets are written) and every draw gets its
// pipeline. The renderer records from that, never from the registry.

#include <ink/ecs/world.hpp>
#include <ink/render/frame_scene.hpp>
#include <ink/render/pipeline_key.hpp>
#include <ink/scene/components.hpp>

#include <span>
#include <vector>

namespace ink::render {

class Renderer;
struct MaterialInfo;
struct MeshInfo;

/// The pipeline flags of an object: double-sided, blended or alpha-tested material, mirrored
/// world matrix, a sampled texture. Style, bits, pass, targets and lights are the caller's to set.
PipelineKey object_key_flags(const MaterialInfo& material, const MeshInfo& mesh,
                             const glm::mat4& world);

/// The light layout of a frame's lights (PipelineKey::lights): their count, each one's type and
/// whether any has a specular colour. Pipelines are specialised on it, so a shader loops over a
/// known number of lights of known types (a loop over a runtime count costs llvmpipe a gather
/// per light field and both sides of every type branch). Never LIGHTS_ANY.
std::uint32_t light_layout(std::span<const GpuLight> lights);

/// The render_prepare system. Holds the renderer it resolves meshes, materials and pipelines
/// with; register it with `schedule.add_system(Stage::RenderPrepare, "style_system",
/// [&s](ecs::World& w) { s.prepare(w); })`.
class StyleSystem {
  public:
    explicit StyleSystem(Renderer& renderer) : m_renderer(renderer) {}

    /// Fills the world's FrameScene resource.
    void prepare(ecs::World& world);
    /// Fills `frame` from the world.
    void prepare(ecs::World& world, FrameScene& frame);
    /// Every key a scene load prewarms: each renderable under every registered style (so a style
    /// switched at run time never compiles in the frame), each style's prewarm_bits(), in every
    /// target layout the renderer may plan, for the scene's light layout.
    [[nodiscard]] std::vector<PipelineKey> prewarm_keys(const ecs::World& world) const;

  private:
    Renderer& m_renderer;
    bool m_warned_unknown = false;
};

/// Lights that show a scene with no Light entities: a key light up and to the left of the
/// camera and a dim fill, scaled to the bounds (k is the DFO constant).
std::vector<GpuLight> default_lights(const glm::vec3& lo, const glm::vec3& hi,
                                     float falloff_k = 10000.0f);

/// A scene Light on an entity with world matrix `world` as the shaders read it.
GpuLight to_gpu_light(const scene::Light& light, const glm::mat4& world);

} // namespace ink::render
