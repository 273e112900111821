#include <ink/tam/image.hpp>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>

namespace ink::tam {

std::uint8_t grey_of(double ink) {
    const double v = std::round((1.0 - std::clamp(ink, 0.0, 1.0)) * 255.0);
    return static_cast<std::uint8_t>(v);
}

double mean_tone(std::span<const std::uint8_t> pixels) {
    if (pixels.empty()) {
        return 0.0;
    }
    std::uint64_t sum = 0;
    for (std::uint8_t v : pixels) {
        sum += v;
    }
    return 1.0 - static_cast<double>(sum) / (255.0 * static_cast<double>(pixels.size()));
}

double block_uniformity(std::span<const std::uint8_t> pixels, int size, int blocks) {
    if (size <= 0 || blocks <= 0 || size % blocks != 0 ||
        pixels.size() != static_cast<std::size_t>(size) * static_cast<std::size_t>(size)) {
        return 0.0;
    }
    const int side = size / blocks;
    double sum = 0.0;
    double sum2 = 0.0;
    for (int by = 0; by < blocks; ++by) {
        for (int bx = 0; bx < blocks; ++bx) {
            std::uint64_t grey = 0;
            for (int y = by * side; y < (by + 1) * side; ++y) {
                for (int x = bx * side; x < (bx + 1) * side; ++x) {
                    grey += pixels[static_cast<std::size_t>(y * size + x)];
                }
            }
            const double tone = 1.0 - static_cast<double>(grey) / (255.0 * side * side);
            sum += tone;
            sum2 += tone * tone;
        }
    }
    const double n = static_cast<double>(blocks) * blocks;
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

Result<void> write_png(const std::filesystem::path& path, const GreyImage& image) {
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) {
        return ink::error(ErrorKind::Io,
                          path.string() + ": cannot create image writer: " + OIIO::geterror());
    }
    const OIIO::ImageSpec spec(image.width, image.height, 1, OIIO::TypeDesc::UINT8);
    if (!out->open(path.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) || !out->close()) {
        return ink::error(ErrorKind::Io, path.string() + ": cannot write: " + out->geterror());
    }
    return {};
}

Result<GreyImage> read_png(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        return ink::error(ErrorKind::NotFound, path.string() + ": no such image");
    }
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        return ink::error(ErrorKind::InvalidInput,
                          path.string() + ": cannot read image: " + OIIO::geterror());
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels != 1) {
        return ink::error(ErrorKind::InvalidInput, path.string() +
                                                       ": expected 1 grey channel, found " +
                                                       std::to_string(spec.nchannels));
    }
    GreyImage img;
    img.width = spec.width;
    img.height = spec.height;
    img.pixels.resize(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height));
    if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT8, img.pixels.data())) {
        return ink::error(ErrorKind::InvalidInput,
                          path.string() + ": cannot decode: " + in->geterror());
    }
    return img;
}

} // namespace ink::tam
