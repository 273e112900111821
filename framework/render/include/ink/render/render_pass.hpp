#pragma once
// The frame is a list of passes. Each pass names the targets it reads and writes; the renderer
// times every pass (its own GPU timestamp pair, under its name) and writes a target only when a
// running pass reads it. Plugins add passes (outline hull, edges) with Renderer::add_pass().

#include <ink/core/result.hpp>
#include <ink/gpu/command_list.hpp>
#include <ink/gpu/types.hpp>
#include <ink/render/frame_scene.hpp>

#include <cstdint>
#include <string_view>

namespace ink::ecs {
class World;
}

namespace ink::gpu {
class Device;
}

namespace ink::render {

class Renderer;
class StyleLibrary;

/// The frame's render targets.
enum class Target : std::uint8_t {
    Color,  ///< display-referred scene colour (RGBA8)
    Normal, ///< view-space normal + view depth (in SceneTargetImages::geometry)
    Id,     ///< the frame's object: id_target_value, 0 = background (in the geometry target)
    Depth,  ///< D32
    Output, ///< the swapchain or offscreen image
};
/// A set of Targets (bit i: Target i).
using TargetSet = std::uint32_t;

/// The bit of one target.
constexpr TargetSet target_bit(Target t) {
    return TargetSet{1} << static_cast<unsigned>(t);
}

/// The scene targets' images (recreated on resize).
struct SceneTargetImages {
    gpu::ImageId color;
    gpu::ImageId geometry; ///< Target::Normal and Target::Id (GeometryTexel)
    gpu::ImageId depth;
    gpu::Extent extent;
};

/// What a pass records with.
struct PassContext {
    gpu::CommandList& cmd;
    gpu::Device& device;
    const Renderer& renderer; ///< meshes, materials, samplers
    const FrameScene& frame;
    const SceneTargetImages& targets;
    gpu::ImageId output;
    gpu::Format output_format;
    gpu::Extent extent;
    /// Descriptor writes of set 0 (frame uniforms + object data); bind with bind_frame_set().
    std::span<const gpu::SetWrite> frame_set;
    /// Set 3: the frame's ObjectData as uniform blocks, `object_stride` bytes apart.
    gpu::DescriptorSetId object_set;
    std::uint32_t object_stride = 0;

    /// Binds set 0 (FrameUniforms, ObjectData[]) for draws of scene objects.
    void bind_frame_set() const { cmd.bind_transient_set(gpu::SET_FRAME, frame_set); }
    /// Binds set 3 at the frame's ObjectData `index` (what the scene shaders' `object` reads).
    void bind_object(std::uint32_t index) const {
        cmd.bind_set(gpu::SET_OBJECT, object_set, index * object_stride);
    }
};

/// What a pass prewarms with at load.
struct PassPrewarm {
    gpu::Device& device;
    StyleLibrary& styles;
    gpu::Format output_format;
};

/// One pass of the frame.
class RenderPass {
  public:
    virtual ~RenderPass() = default;
    /// The name timing, the HUD and the capture report show ("scene", "composite", ...).
    [[nodiscard]] virtual std::string_view name() const = 0;
    /// Targets the pass samples or loads.
    [[nodiscard]] virtual TargetSet reads() const = 0;
    /// Targets the pass writes.
    [[nodiscard]] virtual TargetSet writes() const = 0;
    /// render_prepare, after the style system wrote the draw list: gathers the pass's own work
    /// (`world` is null for frames built by hand). Returns whether the pass runs this frame.
    virtual bool prepare(const ecs::World* /*world*/, FrameScene& /*frame*/) { return true; }
    /// render_prepare, once the plan is made: resolves the pass's pipelines (pipelines are
    /// created at load only; see StyleLibrary::freeze()).
    virtual Result<void> resolve(FrameScene& /*frame*/, StyleLibrary& /*styles*/,
                                 gpu::Device& /*device*/) {
        return {};
    }
    /// Load time: creates every pipeline the pass may use, so no frame compiles one.
    virtual Result<void> prewarm(PassPrewarm& /*ctx*/) { return {}; }
    /// Records the pass (its own begin_pass / end_pass).
    virtual Result<void> record(PassContext& ctx) = 0;
};

} // namespace ink::render
