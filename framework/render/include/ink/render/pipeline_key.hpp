#pragma once
// PipelineKey: everything that selects a pipeline, packed into 128 bits and hashed as raw bytes.
// The framework owns the style id, pass, flags, target layout and light layout; the 32 style
// bits belong to the style (it packs them from an object's parameters and unpacks them in
// specialize()).

#include <ink/scene/components.hpp>

#include <cstdint>
#include <cstring>
#include <functional>
#include <type_traits>

namespace ink::render {

/// Which pass a pipeline draws in.
enum class PassKind : std::uint8_t {
    Scene,       ///< the object itself into colour (+ normal + id) + depth
    OutlineHull, ///< inverted hull (front faces culled, pushed along outline normals)
};

/// PipelineKey::flags bits.
enum PipelineFlags : std::uint8_t {
    KEY_FRONT_CLOCKWISE = 1u << 0, ///< negative-determinant transform: winding flipped
    KEY_DOUBLE_SIDED = 1u << 1,    ///< no culling
    KEY_ALPHA_BLEND = 1u << 2,     ///< blended (drawn after opaque objects)
    KEY_ALPHA_MASK = 1u << 3,      ///< alpha tested against the material's cutoff
    KEY_NO_UV = 1u << 4,           ///< the mesh has no texture coordinates (vertex layout bit)
    KEY_TEXTURED = 1u << 5,        ///< a base colour texture is sampled (material + UVs)
    KEY_UNLIT = 1u << 6,           ///< KHR_materials_unlit: the base colour, no lighting
    KEY_EMISSIVE = 1u << 7,        ///< the material emits (emissive != 0): glows are computed
};

/// PipelineKey::targets bits: what a pipeline writes besides colour and depth. The frame's pass
/// list decides them (a target no pass reads is not written). Both live in the one geometry
/// target (SceneTargets::geometry), so a frame plans them together.
enum TargetBits : std::uint8_t {
    TARGET_NORMAL = 1u << 0, ///< view-space normal + view depth
    TARGET_ID = 1u << 1,     ///< ObjectData index + 1 and tag, 0 = background
};
/// Both TargetBits: the geometry target holds them.
inline constexpr std::uint8_t TARGET_GEOMETRY = TARGET_NORMAL | TARGET_ID;
/// Whether target bits include the geometry target (either of its two parts).
constexpr bool has_geometry(std::uint8_t targets) {
    return (targets & TARGET_GEOMETRY) != 0;
}
/// The layout a frame draws target bits with: the geometry target's two parts, or neither.
constexpr std::uint8_t geometry_layout(std::uint8_t targets) {
    return has_geometry(targets) ? TARGET_GEOMETRY : std::uint8_t{0};
}

/// PipelineKey::lights for pipelines that draw any set of lights (a loop over the frame's light
/// count): the fallback when a frame's light layout was not prewarmed.
inline constexpr std::uint32_t LIGHTS_ANY = 0;

/// A PipelineKey::lights other than LIGHTS_ANY, taken apart as render::light_layout() packs it:
/// bits 0-3 the light count + 1, two bits of type per light from bit 4 (scene::LightType), bit 20
/// whether any light has a specular colour, from bit 21 one bit per light that has, bit 29 whether
/// any light has a range.
constexpr std::uint32_t layout_light_count(std::uint32_t lights) {
    return (lights & 0xfu) - 1u;
}
/// The two type bits of every light, light 0 lowest (LIGHT_TYPES in lighting.glsl).
constexpr std::uint32_t layout_light_types(std::uint32_t lights) {
    return (lights >> 4) & 0xffffu;
}
constexpr bool layout_has_specular(std::uint32_t lights) {
    return ((lights >> 20) & 1u) != 0;
}
/// One bit per light with a specular colour, light 0 lowest (LIGHT_SPECULAR in lighting.glsl).
constexpr std::uint32_t layout_specular_lights(std::uint32_t lights) {
    return (lights >> 21) & 0xffu;
}
constexpr bool layout_has_range(std::uint32_t lights) {
    return ((lights >> 29) & 1u) != 0;
}

/// Compact pipeline selector. Trivially copyable, no padding: hashed and compared as bytes.
struct PipelineKey {
    scene::StyleId style = 0;          ///< registered style (render::StyleLibrary)
    std::uint8_t pass = 0;             ///< PassKind
    std::uint8_t flags = 0;            ///< PipelineFlags
    std::uint8_t targets = 0;          ///< TargetBits
    std::uint32_t style_bits = 0;      ///< owned by the style: its variant (shades, bands, modes)
    std::uint32_t lights = LIGHTS_ANY; ///< the frame's light layout (light_layout())
    std::uint32_t reserved = 0;        ///< zero (keeps the key free of padding)

    /// The first 64 bits: style, pass, flags, targets and style bits.
    [[nodiscard]] std::uint64_t bits() const {
        std::uint64_t v;
        std::memcpy(&v, this, sizeof(v));
        return v;
    }
    friend bool operator==(const PipelineKey& a, const PipelineKey& b) {
        return a.bits() == b.bits() && a.lights == b.lights && a.reserved == b.reserved;
    }
};
static_assert(sizeof(PipelineKey) == 16);
static_assert(std::is_trivially_copyable_v<PipelineKey>);
static_assert(std::has_unique_object_representations_v<PipelineKey>);

/// Hash functor for unordered containers.
struct PipelineKeyHash {
    std::size_t operator()(const PipelineKey& k) const {
        return std::hash<std::uint64_t>{}(k.bits() ^
                                          (std::uint64_t{k.lights} * 0x9E3779B97F4A7C15ull));
    }
};

} // namespace ink::render
