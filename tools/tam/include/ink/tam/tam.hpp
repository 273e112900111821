#pragma once
// Tonal Art Maps (Praun et al. 2001): T tones x L resolution levels of tileable greyscale
// hatching images, nested in tone and resolution. Generation, saving and loading.
//
// Tone convention: tone = mean ink coverage, 0 = white paper, 1 = full ink. Tone index 0 is the
// lightest. Level l has side size >> (levels - 1 - l), so the defaults give 32, 64, 128, 256.

#include <ink/core/result.hpp>
#include <ink/tam/image.hpp>
#include <ink/tam/stroke.hpp>
#include <ink/tam/style.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ink::tam {

/// Everything that determines a TAM; the same parameters give byte-identical images.
struct TamParams {
    Style style = Style::Hatch;   ///< stroke style
    Order order = Order::Forward; ///< selection order
    int tones = 6;                ///< number of tones T (1..32)
    int levels = 4;               ///< number of resolution levels L
    int size = 256;               ///< side of the finest level, power of two in 8..1024
    int candidates = 1000;        ///< candidate strokes per selection, K (paper: 1000)
    std::uint64_t seed = 1;       ///< random seed
    std::vector<double> targets;  ///< target tone per tone index; empty = default_targets()
    bool pyramid = true;          ///< false: fitness on the image only (the paper's TAMs)
    double overlap_penalty = 0.1; ///< weight of ink laid on existing ink in the fitness
    std::optional<StyleParams> style_params; ///< overrides style_params(style, tones)
    int threads = 0;                         ///< worker threads; 0 = all cores (result is the same)
    std::function<void(double)> progress;    ///< called with the fraction done, 0..1
};

/// Default target tones: 0.8 * (t + 1) / T, evenly spaced from light to 0.8 (see docs/tam.md).
std::vector<double> default_targets(int tones);

/// Checks parameter ranges; the error names the parameter and the accepted range.
Result<void> validate(const TamParams& params);

/// Side of resolution level `level` (0 = coarsest).
int level_size(const TamParams& params, int level);

/// One image of a TAM with its measured properties.
struct TamImage {
    int tone = 0;                     ///< tone index, 0 = lightest
    int level = 0;                    ///< resolution level, 0 = coarsest
    int size = 0;                     ///< side in pixels
    std::vector<std::uint8_t> pixels; ///< size * size grey values, 255 = white paper
    double target = 0.0;              ///< target mean tone
    double measured = 0.0;            ///< mean tone of `pixels`
    double uniformity = 0.0;          ///< block_uniformity(pixels) over an 8x8 block grid
    int strokes = 0;                  ///< strokes drawn in this image
};

/// A generated or loaded TAM: tones x levels images, index = level * tones + tone.
struct Tam {
    TamParams params;             ///< what produced it (progress callback not kept)
    std::vector<TamImage> images; ///< level-major
    std::vector<Stroke> strokes;  ///< every stroke, in selection order (generated only)
    std::vector<std::vector<std::uint32_t>> stroke_sets; ///< per image, ids into strokes (ditto)

    /// The image of a tone at a level.
    [[nodiscard]] const TamImage& image(int tone, int level) const;
    /// Largest |measured - target| over all images.
    [[nodiscard]] double max_tone_error() const;
    /// Mean uniformity figure over all images.
    [[nodiscard]] double mean_uniformity() const;
};

/// Generates a TAM in memory; fails only on invalid parameters.
Result<Tam> generate_tam(const TamParams& params);

/// Writes tone{T}_{SIZE}.png for every image and tam.json into dir (created if missing).
Result<void> save_tam(const Tam& tam, const std::filesystem::path& dir);

/// Loads a folder written by save_tam(); errors name the file and the JSON path.
Result<Tam> load_tam(const std::filesystem::path& dir);

/// File name of an image: tone{T}_{SIZE}.png.
std::string image_file_name(int tone, int size);

/// The engine's default TAM folder of a style: <asset_dir>/tams/<style>.
std::filesystem::path default_tam_dir(Style style);

/// Loads the engine's default TAM of a style.
Result<Tam> load_default_tam(Style style);

/// Image grid for documentation: tones across, levels down, each at its native size on a
/// cell of the finest size, separated by `gap` pixels of mid grey.
GreyImage compose_grid(const Tam& tam, int gap = 8);

} // namespace ink::tam
