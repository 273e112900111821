#pragma once
// PipelineKey: everything that selects a pipeline, packed into 64 bits and hashed as raw bytes.

#include <ink/scene/components.hpp>

#include <cstdint>
#include <cstring>
#include <functional>
#include <type_traits>

namespace ink::render {

/// Which pass a pipeline draws in.
enum class PassKind : std::uint8_t {
    Scene,       ///< the object itself into colour + normal + id + depth
    OutlineHull, ///< inverted hull (front faces culled, pushed along outline normals)
};

/// PipelineKey::flags bits.
enum PipelineFlags : std::uint8_t {
    KEY_FRONT_CLOCKWISE = 1u << 0, ///< negative-determinant transform: winding flipped
    KEY_DOUBLE_SIDED = 1u << 1,    ///< no culling
    KEY_ALPHA_BLEND = 1u << 2,     ///< blended (drawn after opaque objects)
    KEY_ALPHA_MASK = 1u << 3,      ///< alpha tested against the material's cutoff
};

/// Compact pipeline selector. Trivially copyable, no padding: hashed and compared as bytes.
struct PipelineKey {
    std::uint8_t model = 0;   ///< scene::ShadingModel
    std::uint8_t pass = 0;    ///< PassKind
    std::uint8_t shades = 0;  ///< n_s (styles that quantize), else 0
    std::uint8_t bands = 0;   ///< cel-bands band count, else 0
    std::uint8_t flags = 0;   ///< PipelineFlags
    std::uint8_t variant = 0; ///< style-specific variant bits (e.g. hatch mode, UV source)
    std::uint8_t targets = 0; ///< target layout id (0: the standard scene targets)
    std::uint8_t reserved = 0;

    [[nodiscard]] scene::ShadingModel shading() const {
        return static_cast<scene::ShadingModel>(model);
    }
    [[nodiscard]] std::uint64_t bits() const {
        std::uint64_t v;
        std::memcpy(&v, this, sizeof(v));
        return v;
    }
    friend bool operator==(const PipelineKey& a, const PipelineKey& b) {
        return a.bits() == b.bits();
    }
};
static_assert(sizeof(PipelineKey) == 8);
static_assert(std::is_trivially_copyable_v<PipelineKey>);
static_assert(std::has_unique_object_representations_v<PipelineKey>);

/// Hash functor for unordered containers.
struct PipelineKeyHash {
    std::size_t operator()(const PipelineKey& k) const {
        return std::hash<std::uint64_t>{}(k.bits());
    }
};

} // namespace ink::render
