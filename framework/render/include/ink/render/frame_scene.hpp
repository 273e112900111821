#pragma once
// FrameScene: one frame as data. render_prepare (the style system and the passes' prepare
// hooks) writes it; the renderer records from it and never reads the live registry.

#include <ink/core/result.hpp>
#include <ink/render/draw_list.hpp>
#include <ink/render/gpu_types.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace ink::render {

/// What the renderer decided for a frame in render_prepare: which passes run and which scene
/// targets the scene pass writes (only those a running pass reads).
struct FramePlan {
    std::vector<bool> active;       ///< per pass, in Renderer::pass_names() order
    std::uint8_t scene_targets = 0; ///< TargetBits the scene pass writes besides colour, depth
    bool depth_read = false;        ///< a later pass reads the depth target (else not stored)
    bool direct_output = false;     ///< the scene pass draws into the output (composite skipped)
    bool valid = false;             ///< false until Renderer::plan_frame() ran
};

/// World resource: the frame as data.
struct FrameScene {
    DrawList draws;
    RenderView view;
    std::vector<GpuLight> lights;
    FramePlan plan;
    /// Scene targets (TargetBits) written even when no pass reads them: for a caller that reads
    /// them back (tests, picking the object under a cursor: the geometry target's id holds the
    /// ObjectData index + 1, render::id_target_object, and that object's ids.x is its entity's
    /// index + 1).
    std::uint8_t extra_targets = 0;
    float time = 0.0f;                             ///< seconds, for styles that animate
    float shininess = 32.0f;                       ///< Phong exponent of the paper's lighting
    glm::vec4 clear_color{1.0f, 1.0f, 1.0f, 1.0f}; ///< display-referred (paper white)
    float aspect = 16.0f / 9.0f; ///< render target aspect, set by the app before render_prepare
    bool from_camera = false;    ///< false: no active Camera, the view frames the scene bounds
    std::uint32_t culled = 0;    ///< objects outside the view this frame
    glm::vec3 bounds_min{0.0f};  ///< world bounds of every visible renderable
    glm::vec3 bounds_max{0.0f};
    float default_falloff_k = 10000.0f; ///< k of the default lights (used when no Light exists)
    /// Set when render_prepare could not resolve the frame (e.g. a pipeline failed to build);
    /// the renderer refuses to record it.
    std::optional<Error> error;
};

} // namespace ink::render
