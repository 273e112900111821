#pragma once
// Greyscale images of a TAM (255 = white paper, 0 = full ink), their tone measures and PNG I/O.

#include <ink/core/result.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace ink::tam {

/// An 8-bit greyscale image, row-major; 255 is white paper and 0 full ink.
struct GreyImage {
    int width = 0;                    ///< pixels
    int height = 0;                   ///< pixels
    std::vector<std::uint8_t> pixels; ///< width * height grey values
};

/// Grey value of an ink coverage in [0, 1], rounded to nearest (monotone, so nesting survives).
std::uint8_t grey_of(double ink);

/// Mean tone = mean ink coverage of the pixels (0 = white, 1 = black).
double mean_tone(std::span<const std::uint8_t> pixels);

/// Uniformity figure: standard deviation of the mean tone over a blocks x blocks grid of equal
/// square blocks of a size x size image (lower is more uniform). size must divide by blocks.
double block_uniformity(std::span<const std::uint8_t> pixels, int size, int blocks = 8);

/// Writes an 8-bit single-channel PNG.
Result<void> write_png(const std::filesystem::path& path, const GreyImage& image);

/// Reads a PNG (or any format OpenImageIO reads) as 8-bit grey; refuses multi-channel images.
Result<GreyImage> read_png(const std::filesystem::path& path);

} // namespace ink::tam
