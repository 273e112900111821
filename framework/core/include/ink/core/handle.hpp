#pragma once
// Small typed handles (index + generation) that components hold instead of pointers or Vk*.

#include <compare>
#include <cstdint>

namespace ink {

/// A typed index into a pool, with a generation that detects reuse after release.
template <class Tag>
struct Handle {
    static constexpr std::uint32_t INVALID = 0xffffffffu;
    std::uint32_t index = INVALID;
    std::uint32_t generation = 0;

    [[nodiscard]] constexpr bool valid() const { return index != INVALID; }
    friend constexpr auto operator<=>(const Handle&, const Handle&) = default;
};

struct MeshTag;
struct MaterialTag;
struct TextureTag;

using MeshHandle = Handle<MeshTag>;         ///< a mesh in the renderer's mesh pool
using MaterialHandle = Handle<MaterialTag>; ///< a material in the renderer's material pool
using TextureHandle = Handle<TextureTag>;   ///< a texture in the renderer's texture pool

} // namespace ink
