#pragma once
// CPU-side geometry, materials and images: what the asset loader and the procedural mesh
// builders produce and what the renderer uploads.

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ink::scene {

/// The one vertex layout every style reads (interleaved, 44 bytes).
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    /// Normal averaged over every vertex at the same position, so an inverted hull pushed along
    /// it does not tear at hard edges.
    glm::vec3 outline_normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
};

/// An indexed triangle list with its bounds.
struct MeshData {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices; ///< triangle list, counter-clockwise front faces
    glm::vec3 bounds_min{0.0f};
    glm::vec3 bounds_max{0.0f};
    bool has_uv = false;        ///< false: hatching falls back to object-space coordinates
    std::int32_t material = -1; ///< index into the model's materials, -1 for the default
};

/// How alpha is treated (glTF alphaMode).
enum class AlphaMode : std::uint8_t { Opaque, Mask, Blend };

/// Texture sampler state (glTF sampler).
struct SamplerData {
    enum class Wrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };
    enum class Filter : std::uint8_t { Nearest, Linear };
    Wrap wrap_u = Wrap::Repeat;
    Wrap wrap_v = Wrap::Repeat;
    Filter mag = Filter::Linear;
    Filter min = Filter::Linear;
    bool mipmaps = true;
};

/// A decoded 8-bit RGBA image.
struct ImageData {
    std::string name;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> rgba; ///< width * height * 4 bytes, row-major, top row first
};

/// A material after glTF's metallic-roughness model, reduced to what the styles use.
struct MaterialData {
    std::string name;
    glm::vec4 base_color{1.0f};         ///< linear RGBA factor
    std::int32_t base_color_image = -1; ///< index into the model's images (sRGB), -1 for none
    SamplerData sampler;
    glm::vec3 emissive{0.0f};
    AlphaMode alpha_mode = AlphaMode::Opaque;
    float alpha_cutoff = 0.5f;
    bool double_sided = false;
    bool unlit = false;        ///< KHR_materials_unlit
    glm::vec2 uv_offset{0.0f}; ///< KHR_texture_transform
    glm::vec2 uv_scale{1.0f};
    float uv_rotation = 0.0f;
};

} // namespace ink::scene
