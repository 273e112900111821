#pragma once
// API-neutral description of a graphics pipeline. Styles produce these; the Device turns them
// into VkPipelines, memoised by the hash of the whole description.

#include <ink/gpu/types.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ink::gpu {

/// Vertex input layouts known to the backend.
enum class VertexLayout : std::uint8_t {
    None, ///< no vertex buffer (full-screen triangle generated in the shader)
    Mesh, ///< ink::scene::Vertex: position, normal, outline normal, uv (44 bytes)
    /// ink::scene::Vertex without the outline normal (locations 0, 1, 3): the scene styles'
    /// mesh.vert, so lavapipe fetches no attribute the shader drops.
    MeshSurface,
    /// ink::scene::Vertex's position and normal alone (locations 0, 1): mesh.vert without uv.
    MeshPositionNormal,
    Hud, ///< 2D position, uv, RGBA8 colour (20 bytes, Dear ImGui's ImDrawVert)
};

/// Face culling.
enum class CullMode : std::uint8_t { None, Back, Front };
/// Which winding is front-facing.
enum class FrontFace : std::uint8_t { CounterClockwise, Clockwise };
/// Depth comparison.
enum class CompareOp : std::uint8_t { Less, LessOrEqual, Greater, Always };
/// Colour blending per attachment.
enum class BlendMode : std::uint8_t { Opaque, Alpha, Premultiplied };

/// One specialisation constant (shared by both shader stages).
struct SpecConstant {
    std::uint32_t id = 0;
    std::uint32_t value = 0; ///< bit pattern (int, uint or float)
};

/// Most colour attachments a pipeline writes.
inline constexpr std::uint32_t MAX_COLOR_TARGETS = 4;

/// Everything that defines a graphics pipeline.
struct PipelineDesc {
    std::string name;            ///< debug name
    std::string vertex_shader;   ///< SPIR-V file in the shader dir, e.g. "mesh.vert.spv"
    std::string fragment_shader; ///< e.g. "plain.frag.spv"
    VertexLayout vertex_layout = VertexLayout::Mesh;
    CullMode cull = CullMode::Back;
    FrontFace front_face = FrontFace::CounterClockwise;
    bool depth_test = true;
    bool depth_write = true;
    CompareOp depth_compare = CompareOp::Less;
    std::uint32_t color_count = 1;
    std::array<Format, MAX_COLOR_TARGETS> color_formats{};
    std::array<BlendMode, MAX_COLOR_TARGETS> blend{};
    Format depth_format = Format::Undefined;
    std::vector<SpecConstant> spec_constants;
};

/// Stable hash of the whole description (names, state, formats, constants).
std::uint64_t hash(const PipelineDesc& desc);

} // namespace ink::gpu
