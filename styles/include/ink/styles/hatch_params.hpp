#pragma once
// HatchParams and CombinedParams: the parameter components of the hatch and combined styles
// (Tonal Art Maps after Praun et al. 2001, blended per pixel from the paper's lighting).

#include <cstdint>

namespace ink::styles {

/// How the tone of a pixel picks and weights TAM tones (hatch.frag specialisation constant 0).
enum class HatchBlend : std::uint8_t {
    TwoTone = 0, ///< uniform tone spacing, linear weights between the two adjacent tones
    Table1 = 1,  ///< a fixed threshold table (docs/styles.md: not the paper's published numbers)
    SixWay = 2,  ///< Praun's blend of the six tones at once (6-tone TAMs only)
};

/// Where the TAM is laid on the surface (hatch.frag specialisation constant 1).
enum class HatchCoords : std::uint8_t {
    Uv = 0,     ///< mesh UVs x hatch_scale; meshes without UVs fall back to Object
    Object = 1, ///< object-space triplanar (no UVs needed)
    Screen = 2, ///< screen space, the "shower door" look
};

/// The cel model a combined object multiplies its hatching with.
enum class CelModel : std::uint8_t {
    Rgb = 0,   ///< cel-rgb
    Hsl = 1,   ///< cel-hsl (the paper's)
    Bands = 2, ///< cel-bands
};

/// Which comes first in a combined object.
enum class CombineOrder : std::uint8_t {
    CelThenHatch = 0, ///< C_out = C_TAM x C_cel (the paper's eq. 16)
    HatchThenCel = 1, ///< the cel quantizer acts on the hatched colour (the paper's other order)
};

/// Most hatch_scale a file may give.
inline constexpr double MAX_HATCH_SCALE = 1000.0;

/// Per-object parameters of hatch and combined.
struct HatchParams {
    /// The TAM: an index into the style library's TAM set (what "tam": "crosshatch" parses to;
    /// styles::add_tam registers one from code). 0 is the default TAM, assets/tams/hatch.
    std::uint16_t tam = 0;
    /// TAM tiles per UV unit (uv); a quarter of that per object-space unit (object: like UVs,
    /// strokes scale with the object) and per 256 pixels (screen). In (0, 1000].
    float hatch_scale = 4.0f;
    HatchBlend blend = HatchBlend::TwoTone;
    HatchCoords coords = HatchCoords::Uv;
};

/// Per-object parameters only combined has; its cel parameters are a CelParams.
struct CombinedParams {
    CelModel cel = CelModel::Hsl;
    CombineOrder order = CombineOrder::CelThenHatch;
};

} // namespace ink::styles
