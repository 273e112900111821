#pragma once
// CelParams: the parameter component the three cel styles share, so switching an object between
// cel-rgb, cel-hsl and cel-bands keeps its settings.

#include <glm/glm.hpp>

#include <array>
#include <cstdint>

namespace ink::styles {

/// Most light bands cel-bands may have.
inline constexpr int MAX_BANDS = 4;
/// Most shades (n_s) a cel style quantizes to.
inline constexpr int MAX_SHADES = 16;
/// n_s of an object without CelParams.
inline constexpr int DEFAULT_SHADES = 4;
/// Band count of an object without CelParams.
inline constexpr int DEFAULT_BANDS = 3;

/// Per-object parameters of cel-rgb, cel-hsl and cel-bands.
struct CelParams {
    std::uint8_t shades = DEFAULT_SHADES; ///< n_s for cel-rgb / cel-hsl (1..MAX_SHADES)
    float dark_floor = 0.12f;           ///< cel-rgb / cel-hsl: quantized values never go below this
    std::uint8_t bands = DEFAULT_BANDS; ///< cel-bands: number of bands (1..MAX_BANDS)
    /// cel-bands: band i covers intensities from thresholds[i-1] (0 for the first) up to
    /// thresholds[i]; the last band extends to infinity. bands - 1 values are used.
    std::array<float, MAX_BANDS> thresholds{0.25f, 0.6f, 1.0f, 1.0f};
    /// cel-bands: the colour the base colour is multiplied with in each band.
    std::array<glm::vec3, MAX_BANDS> band_colors{glm::vec3(0.3f), glm::vec3(0.65f), glm::vec3(1.0f),
                                                 glm::vec3(1.0f)};
};

} // namespace ink::styles
