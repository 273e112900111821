#pragma once
// The API-neutral renderer: owns meshes, textures and materials on the GPU and records a frame
// from a planned FrameScene as a list of passes (scene, then what plugins add, then composite
// and HUD). It does not know whether the output is a swapchain image or an offscreen target.

#include <ink/core/handle.hpp>
#include <ink/core/result.hpp>
#include <ink/gpu/device.hpp>
#include <ink/render/draw_list.hpp>
#include <ink/render/frame_scene.hpp>
#include <ink/render/gpu_types.hpp>
#include <ink/render/render_pass.hpp>
#include <ink/render/style_library.hpp>
#include <ink/scene/mesh_data.hpp>

#include <glm/glm.hpp>

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ink::render {

/// What the renderer knows of an uploaded mesh.
struct MeshInfo {
    gpu::BufferId vertices;
    gpu::BufferId indices;
    std::uint32_t index_count = 0;
    glm::vec3 bounds_min{0.0f};
    glm::vec3 bounds_max{0.0f};
    bool has_uv = false;
};

/// What the renderer knows of a material.
struct MaterialInfo {
    scene::MaterialData data;
    gpu::DescriptorSetId set;
    bool has_texture = false;
};

/// Records extra work after the composite (the HUD): called with the output image bound as
/// the only colour attachment of an open pass of the given size and format.
using OverlayFn = std::function<void(gpu::CommandList&, gpu::Extent, gpu::Format)>;

class ScenePass;
class HudOverlayPass;

/// Frame textures a renderer binds for every draw of scene objects (set 0, bindings
/// FRAME_TEXTURE_BINDING and the next).
inline constexpr std::uint32_t FRAME_TEXTURES = 2;
/// Set 0 binding of frame texture 0.
inline constexpr std::uint32_t FRAME_TEXTURE_BINDING = 2;

/// The renderer. One per Device.
class Renderer {
  public:
    Renderer(gpu::Device& device, StyleLibrary& styles);
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;
    ~Renderer();

    /// Uploads a mesh (vertices + indices); returns its handle.
    Result<MeshHandle> add_mesh(const scene::MeshData& mesh);
    /// Uploads an RGBA8 image as a texture (sRGB when it holds colour), with mipmaps.
    Result<TextureHandle> add_texture(const scene::ImageData& image, bool srgb,
                                      const scene::SamplerData& sampler = {});
    /// A material with an optional base colour texture.
    Result<MaterialHandle> add_material(const scene::MaterialData& material,
                                        TextureHandle base_color = {});
    /// Finishes pending uploads (call after loading, before the first frame).
    Result<void> finish_uploads();

    [[nodiscard]] const MeshInfo& mesh(MeshHandle handle) const;
    [[nodiscard]] const MaterialInfo& material(MaterialHandle handle) const;
    /// The default white material.
    [[nodiscard]] MaterialHandle default_material() const { return m_default_material; }
    /// A nearest-filtering, clamped sampler (for passes that read targets texel by texel).
    [[nodiscard]] gpu::SamplerId point_sampler() const { return m_point_sampler; }

    /// Makes `image` frame texture `slot` (< FRAME_TEXTURES): bound at set 0, binding
    /// FRAME_TEXTURE_BINDING + slot for every scene draw from the next frame on. A style's own
    /// GPU resource (the hatching TAM array), set from StyleProgram::prepare_gpu. The renderer
    /// owns the image from then on: it destroys it when it is replaced and at teardown.
    void set_frame_texture(std::uint32_t slot, gpu::ImageId image, gpu::SamplerId sampler);
    /// The image of frame texture `slot` (invalid when none is set: a stand-in is bound).
    [[nodiscard]] gpu::ImageId frame_texture(std::uint32_t slot) const;

    /// Adds a pass to the frame, before the pass named `before` (by default the composite).
    void add_pass(std::unique_ptr<RenderPass> pass, std::string_view before = "composite");
    /// The passes in frame order; the names timing, the HUD and the capture report show.
    [[nodiscard]] std::vector<std::string> pass_names() const;
    /// The scene-target layouts (TargetBits) plan_frame() may choose: none, and what each pass
    /// that may run reads. Pipelines are prewarmed for each.
    [[nodiscard]] std::vector<std::uint8_t> scene_target_layouts() const;

    /// Load time, after the scene is parsed: runs every style's prepare_gpu() (their frame
    /// textures), finishes the uploads, and creates the pipelines the passes need for an output
    /// format (composite, HUD, the passes' own), so the first frame compiles nothing. Call with
    /// the presenter's format: an output in the scene colour format lets frames draw straight
    /// into it (no composite).
    Result<void> prepare(gpu::Format output);
    /// render_prepare: asks each pass whether it runs, decides the scene targets (only those a
    /// running pass reads) and resolves every draw's pipeline. The style system calls it;
    /// frames built by hand call it before record().
    Result<void> plan_frame(FrameScene& frame, const ecs::World* world = nullptr);
    /// Records the planned frame into `cmd`, drawing into `output` (its size sets the target
    /// size). Recording only binds: every pipeline was resolved by plan_frame().
    Result<void> record(gpu::CommandList& cmd, const FrameScene& frame, gpu::ImageId output);
    /// Draws after the composite into the output (HUD); empty to draw nothing.
    void set_overlay(OverlayFn overlay);

    /// Counters of the last frame's scene pass alone (draws of objects, pipeline binds of
    /// styles), without the other passes.
    [[nodiscard]] const gpu::CommandStats& scene_stats() const;
    /// Scene targets of the last frame (tests read the id and normal targets); a target the
    /// last frame did not write may be stale or invalid. When the scene drew straight into the
    /// output (FramePlan::direct_output), `color` is the output image.
    [[nodiscard]] const SceneTargetImages& targets() const { return m_frame_targets; }
    [[nodiscard]] StyleLibrary& styles() { return m_styles; }
    [[nodiscard]] const StyleLibrary& styles() const { return m_styles; }
    [[nodiscard]] gpu::Device& device() { return m_device; }
    /// Per pass, in pass_names() order: the timestamp index of its begin in the last recorded
    /// frame (UINT32_MAX when it did not run or timestamps are unavailable); end is begin + 1.
    [[nodiscard]] std::span<const std::uint32_t> pass_timestamps() const {
        return m_pass_timestamps;
    }

  private:
    struct FrameBuffers {
        gpu::BufferId uniforms;
        gpu::BufferId objects;
        /// The same ObjectData, object_stride() apart, read as one uniform block per draw
        /// (set 3, object_set): `objects` itself when the stride is sizeof(ObjectData).
        gpu::BufferId object_uniforms;
        gpu::DescriptorSetId object_set;
        std::uint64_t object_capacity = 0;
    };
    Result<void> ensure_targets(gpu::Extent extent, std::uint8_t scene_targets, bool color);
    Result<void> ensure_object_capacity(FrameBuffers& frame, std::size_t count);
    /// Destroys a frame slot's object buffers and set (deferred), keeping its uniforms.
    void destroy_object_buffers(FrameBuffers& frame);
    [[nodiscard]] std::size_t scene_index() const;
    /// sizeof(ObjectData) rounded up to the device's uniform offset alignment.
    [[nodiscard]] std::uint32_t object_stride() const;

    gpu::Device& m_device;
    StyleLibrary& m_styles;
    std::vector<MeshInfo> m_meshes;
    std::vector<gpu::ImageId> m_textures;
    std::vector<gpu::SamplerId> m_texture_samplers;
    std::vector<MaterialInfo> m_materials;
    MaterialHandle m_default_material;
    SceneTargetImages m_targets;
    std::array<FrameBuffers, gpu::FRAMES_IN_FLIGHT> m_frames;
    gpu::SamplerId m_point_sampler;
    std::vector<std::unique_ptr<RenderPass>> m_passes;
    ScenePass* m_scene_pass = nullptr;
    RenderPass* m_composite_pass = nullptr;
    gpu::Format m_output_format = gpu::Format::Undefined; ///< from prepare(): direct output
    SceneTargetImages m_frame_targets;                    ///< what the last frame drew into
    HudOverlayPass* m_hud_pass = nullptr;
    std::vector<std::uint32_t> m_pass_timestamps;
    struct FrameTexture {
        gpu::ImageId image;
        gpu::SamplerId sampler;
    };
    std::array<FrameTexture, FRAME_TEXTURES> m_frame_textures{};
};

} // namespace ink::render
