#pragma once
// The API-neutral renderer: owns meshes, textures and materials on the GPU and records a frame
// (scene pass into colour + normal + id + depth, then composite into the output image) from a
// DrawList. It does not know whether the output is a swapchain image or an offscreen target.

#include <ink/core/handle.hpp>
#include <ink/core/result.hpp>
#include <ink/gpu/device.hpp>
#include <ink/render/draw_list.hpp>
#include <ink/render/gpu_types.hpp>
#include <ink/render/style_library.hpp>
#include <ink/scene/mesh_data.hpp>

#include <glm/glm.hpp>

#include <array>
#include <functional>
#include <span>
#include <string>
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

/// Everything one frame needs besides the draw list.
struct FrameInput {
    RenderView view;
    std::span<const GpuLight> lights;
    const DrawList* draws = nullptr;
    float time = 0.0f;
    float shininess = 32.0f;
    glm::vec4 clear_color{1.0f, 1.0f, 1.0f, 1.0f}; ///< display-referred (paper white)
};

/// Records extra work after the composite (the HUD): called with the output image bound as
/// the only colour attachment of an open pass of the given size and format.
using OverlayFn = std::function<void(gpu::CommandList&, gpu::Extent, gpu::Format)>;

/// Names of the passes the renderer times, in timestamp order (2 timestamps each).
inline constexpr std::array<const char*, 3> PASS_NAMES = {"scene", "composite", "hud"};

/// Scene render targets (recreated on resize).
struct SceneTargetImages {
    gpu::ImageId color;
    gpu::ImageId normal;
    gpu::ImageId id;
    gpu::ImageId depth;
    gpu::Extent extent;
};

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

    /// Creates the pipelines the renderer's own passes need for an output format (composite),
    /// so the first frame compiles nothing. Call at load with the presenter's format.
    Result<void> prepare(gpu::Format output);

    /// Records the frame into `cmd`, drawing into `output` (its size sets the target size).
    Result<void> record(gpu::CommandList& cmd, const FrameInput& input, gpu::ImageId output);
    /// Draws after the composite into the output (HUD); empty to draw nothing.
    void set_overlay(OverlayFn overlay) { m_overlay = std::move(overlay); }

    /// Counters of the last frame's scene pass alone (draws of objects, pipeline binds of
    /// styles), without the composite and HUD passes.
    [[nodiscard]] const gpu::CommandStats& scene_stats() const { return m_scene_stats; }
    /// Scene targets of the last frame (tests read the id and normal targets).
    [[nodiscard]] const SceneTargetImages& targets() const { return m_targets; }
    [[nodiscard]] StyleLibrary& styles() { return m_styles; }
    [[nodiscard]] gpu::Device& device() { return m_device; }
    /// Timestamp index of each PASS_NAMES entry's begin in the last recorded frame
    /// (UINT32_MAX when unavailable); end is begin + 1.
    [[nodiscard]] const std::array<std::uint32_t, PASS_NAMES.size()>& pass_timestamps() const {
        return m_pass_timestamps;
    }

  private:
    struct FrameBuffers {
        gpu::BufferId uniforms;
        gpu::BufferId objects;
        std::uint64_t object_capacity = 0;
    };
    Result<void> ensure_targets(gpu::Extent extent);
    Result<void> ensure_object_capacity(FrameBuffers& frame, std::size_t count);
    Result<gpu::PipelineId> composite_pipeline(gpu::Format output);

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
    std::vector<std::pair<gpu::Format, gpu::PipelineId>> m_composite;
    std::array<std::uint32_t, PASS_NAMES.size()> m_pass_timestamps{};
    OverlayFn m_overlay;
    gpu::CommandStats m_scene_stats;
};

} // namespace ink::render
