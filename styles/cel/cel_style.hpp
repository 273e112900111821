#pragma once
// cel-rgb, cel-hsl and cel-bands: one fragment shader (cel.frag) specialised per model, n_s and
// band count; parameters in CelParams.

#include <ink/render/style_program.hpp>
#include <ink/styles/cel_params.hpp>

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

/// Reads CelParams keys (shades, dark_floor, bands, thresholds, band_colors) present in `in`
/// into `out`; the cel styles' parser, also used by styles that embed cel shading.
Result<void> parse_cel_params(JsonReader& in, CelParams& out);
/// Writes CelParams into style data from `first` on: [first] = (n_s, dark floor, bands, 0),
/// [first + 1] = thresholds, [first + 2 .. first + 5] = band colours, [first + 6] = the
/// thresholds as linear luminance (color::srgb_encode_fit_inverse). `first` is at most
/// STYLE_DATA_VEC4S - 7.
void write_cel_params(const CelParams& p, render::StyleData& out, std::size_t first = 0);

/// One of the three cel shading models (mesh.vert + cel.frag). Key bits: n_s (cel-rgb, cel-hsl)
/// or the band count (cel-bands).
class CelStyle final : public render::StyleProgram {
  public:
    explicit CelStyle(CelMode mode) : m_mode(mode) {}
    /// "cel-rgb", "cel-hsl" or "cel-bands".
    [[nodiscard]] std::string_view name() const override;
    Result<void> parse(JsonReader& in, render::StyleParams& out) const override;
    [[nodiscard]] std::uint32_t key_bits(const ecs::World& world, ecs::Entity e) const override;
    [[nodiscard]] std::uint32_t default_bits() const override;
    void write_object(const ecs::World& world, ecs::Entity e,
                      render::StyleData& out) const override;
    /// Key bits become specialisation constants SHADES or BANDS.
    [[nodiscard]] gpu::PipelineDesc specialize(const render::PipelineKey& key,
                                               const render::SceneTargets& targets) const override;
    /// The key bits of these parameters.
    [[nodiscard]] std::uint32_t bits_of(const CelParams& p) const;

  private:
    CelMode m_mode;
};

} // namespace ink::styles
