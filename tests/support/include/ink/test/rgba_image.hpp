#pragma once
// Reading images the tools wrote, as 8-bit RGBA (link PkgConfig::OIIO).

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace ink::test {

/// An 8-bit RGBA image (empty when the file could not be read).
struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
    [[nodiscard]] const std::uint8_t* at(int x, int y) const {
        return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    }
};

/// Reads any image OpenImageIO reads; missing channels become 255.
inline RgbaImage load_rgba(const std::filesystem::path& path) {
    RgbaImage img;
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        return img;
    }
    const OIIO::ImageSpec spec = in->spec();
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(spec.width) * spec.height *
                                     spec.nchannels);
    in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data());
    in->close();
    img.width = spec.width;
    img.height = spec.height;
    img.rgba.assign(static_cast<std::size_t>(img.width) * img.height * 4, 255);
    for (std::size_t i = 0; i < static_cast<std::size_t>(img.width) * img.height; ++i) {
        for (int c = 0; c < std::min(spec.nchannels, 4); ++c) {
            img.rgba[i * 4 + c] = pixels[i * spec.nchannels + c];
        }
    }
    return img;
}

} // namespace ink::test
