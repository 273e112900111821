#pragma once
// cel-rgb, cel-hsl and cel-bands: one fragment shader (cel.frag) specialised per model, n_s and
// band count.

#include <ink/render/style_library.hpp>

#include <cstdint>

namespace ink::styles {

/// Which cel quantizer a CelStyle runs (cel.frag specialisation constant 0).
enum class CelMode : std::uint32_t {
    Rgb = 0,   ///< cel-rgb: eq. 3 per channel
    Hsl = 1,   ///< cel-hsl: eq. 3 on saturation and lightness, hue kept
    Bands = 2, ///< cel-bands: light intensity into bands, times the base colour
};

/// Specialisation constant ids of cel.frag.
inline constexpr std::uint32_t CEL_CONSTANT_MODE = 0;
inline constexpr std::uint32_t CEL_CONSTANT_SHADES = 1;
inline constexpr std::uint32_t CEL_CONSTANT_BANDS = 2;

/// One of the three cel shading models (mesh.vert + cel.frag).
class CelStyle final : public render::StyleProgram {
  public:
    explicit CelStyle(CelMode mode) : m_mode(mode) {}
    /// "cel-rgb", "cel-hsl" or "cel-bands".
    [[nodiscard]] std::string_view name() const override;
    /// Key shades (n_s) and bands become specialisation constants; 0 means the Style default
    /// (4 shades, 3 bands) and larger values are clamped to 16 shades and MAX_BANDS bands.
    [[nodiscard]] gpu::PipelineDesc specialize(const render::PipelineKey& key,
                                               const render::SceneTargets& targets) const override;

  private:
    CelMode m_mode;
};

} // namespace ink::styles
