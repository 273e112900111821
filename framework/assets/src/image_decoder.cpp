#include <ink/assets/image_decoder.hpp>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <mutex>
#include <string>

namespace ink::assets {
namespace {

std::uint32_t be16(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) << 8 | static_cast<std::uint32_t>(p[1]);
}

std::uint32_t be32(const unsigned char* p) {
    return be16(p) << 16 | be16(p + 2);
}

Result<ImageInfo> probe_png(const unsigned char* p, std::size_t size) {
    // Signature (8), IHDR length (4), "IHDR" (4), width (4), height (4).
    if (size < 24 || std::memcmp(p + 12, "IHDR", 4) != 0) {
        return ink::error(ErrorKind::InvalidInput, "PNG without an IHDR header");
    }
    // Walk the chunks to IEND: a truncated stream is refused here rather than inside libpng,
    // whose error path in OpenImageIO 2.4.7 longjmps over C++ objects (and leaks them).
    bool data = false;
    std::size_t pos = 8;
    for (;;) {
        if (size - pos < 12) {
            return ink::error(ErrorKind::InvalidInput, "PNG truncated before IEND");
        }
        const std::uint64_t length = be32(p + pos);
        if (length > size - pos - 12) {
            return ink::error(ErrorKind::InvalidInput, "PNG chunk runs past the end");
        }
        data = data || std::memcmp(p + pos + 4, "IDAT", 4) == 0;
        if (std::memcmp(p + pos + 4, "IEND", 4) == 0) {
            break;
        }
        pos += 12 + static_cast<std::size_t>(length);
    }
    if (!data) {
        return ink::error(ErrorKind::InvalidInput, "PNG without image data");
    }
    return ImageInfo{ImageFormat::Png, be32(p + 16), be32(p + 20)};
}

bool is_sof(unsigned char marker) {
    // SOF0..SOF15 except DHT (C4), JPG (C8) and DAC (CC).
    return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

Result<ImageInfo> probe_jpeg(const unsigned char* p, std::size_t size) {
    std::size_t pos = 2;
    while (pos + 4 <= size) {
        if (p[pos] != 0xFF) {
            return ink::error(ErrorKind::InvalidInput, "JPEG marker expected");
        }
        while (pos < size && p[pos] == 0xFF) {
            ++pos; // fill bytes
        }
        if (pos >= size) {
            break;
        }
        const unsigned char marker = p[pos++];
        if (marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
            continue; // standalone markers carry no length
        }
        if (marker == 0xD9 || marker == 0xDA) {
            break; // end of image or start of scan before any frame header
        }
        if (pos + 2 > size) {
            break;
        }
        const std::uint32_t length = be16(p + pos);
        if (length < 2 || pos + length > size) {
            break;
        }
        if (is_sof(marker)) {
            if (length < 7) {
                break;
            }
            // precision (1), height (2), width (2)
            return ImageInfo{ImageFormat::Jpeg, be16(p + pos + 5), be16(p + pos + 3)};
        }
        pos += length;
    }
    return ink::error(ErrorKind::InvalidInput, "JPEG without a frame header");
}

std::string fail(std::string_view name, const std::string& what) {
    return std::string(name) + ": " + what;
}

} // namespace

Result<ImageInfo> probe_image(std::span<const std::byte> bytes) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
    static constexpr unsigned char PNG_MAGIC[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (bytes.size() >= 8 && std::memcmp(p, PNG_MAGIC, 8) == 0) {
        return probe_png(p, bytes.size());
    }
    if (bytes.size() >= 3 && p[0] == 0xFF && p[1] == 0xD8 && p[2] == 0xFF) {
        return probe_jpeg(p, bytes.size());
    }
    return ink::error(ErrorKind::Unsupported, "not a PNG or JPEG image (by its magic bytes)");
}

Result<void> check_image_limits(const ImageInfo& info, const LoadOptions& options,
                                std::string_view name) {
    if (info.width == 0 || info.height == 0) {
        return ink::error(ErrorKind::InvalidInput, fail(name, "image has zero size"));
    }
    if (info.width > options.max_image_side || info.height > options.max_image_side) {
        return ink::error(ErrorKind::InvalidInput,
                          fail(name, std::to_string(info.width) + "x" +
                                         std::to_string(info.height) + " image is over the " +
                                         std::to_string(options.max_image_side) + " px limit"));
    }
    const std::uint64_t bytes = std::uint64_t{info.width} * info.height * 4;
    if (bytes > options.max_image_bytes) {
        return ink::error(
            ErrorKind::InvalidInput,
            fail(name, std::to_string(info.width) + "x" + std::to_string(info.height) +
                           " image decodes to " + std::to_string(bytes >> 20) + " MiB, over the " +
                           std::to_string(options.max_image_bytes >> 20) + " MiB limit"));
    }
    return {};
}

namespace {

const unsigned char* u8(std::span<const std::byte> b, std::size_t at) {
    return reinterpret_cast<const unsigned char*>(b.data()) + at;
}

// JPEG: copies marker segments up to the scan, leaving out APP2 ICC_PROFILE ones. A malformed
// segment ends the walk (the rest is copied; the decoder reports it).
std::vector<std::byte> strip_jpeg_icc(std::span<const std::byte> b) {
    std::vector<std::byte> out(b.begin(), b.begin() + 2); // SOI
    std::size_t at = 2;
    static constexpr char ICC[] = "ICC_PROFILE"; // then a NUL
    while (at + 4 <= b.size() && b[at] == std::byte{0xFF}) {
        const auto marker = static_cast<std::uint8_t>(b[at + 1]);
        if (marker == 0xDA || marker == 0xD9 || marker == 0xFF || marker == 0x01 ||
            (marker >= 0xD0 && marker <= 0xD7)) {
            break; // the scan, the end, fill bytes or a standalone marker: copy as is
        }
        const std::size_t length = be16(u8(b, at + 2));
        if (length < 2 || at + 2 + length > b.size()) {
            break;
        }
        const bool icc = marker == 0xE2 && length >= 2 + sizeof(ICC) &&
                         std::memcmp(b.data() + at + 4, ICC, sizeof(ICC)) == 0;
        if (!icc) {
            out.insert(out.end(), b.begin() + at, b.begin() + at + 2 + length);
        }
        at += 2 + length;
    }
    out.insert(out.end(), b.begin() + std::min(at, b.size()), b.end());
    return out;
}

// PNG: copies every chunk but iCCP. A malformed chunk ends the walk, as above.
std::vector<std::byte> strip_png_icc(std::span<const std::byte> b) {
    std::vector<std::byte> out(b.begin(), b.begin() + 8); // signature
    std::size_t at = 8;
    while (at + 12 <= b.size()) {
        const std::uint64_t length = be32(u8(b, at));
        if (length > b.size() - at - 12) {
            break;
        }
        const bool icc = std::memcmp(b.data() + at + 4, "iCCP", 4) == 0;
        if (!icc) {
            out.insert(out.end(), b.begin() + at, b.begin() + at + 12 + length);
        }
        at += 12 + length;
    }
    out.insert(out.end(), b.begin() + std::min(at, b.size()), b.end());
    return out;
}

} // namespace

std::vector<std::byte> strip_color_profiles(std::span<const std::byte> bytes) {
    const auto starts = [&](std::initializer_list<std::uint8_t> magic) {
        if (bytes.size() < magic.size()) {
            return false;
        }
        std::size_t i = 0;
        for (const std::uint8_t m : magic) {
            if (static_cast<std::uint8_t>(bytes[i++]) != m) {
                return false;
            }
        }
        return true;
    };
    if (starts({0xFF, 0xD8})) {
        return strip_jpeg_icc(bytes);
    }
    if (starts({0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) {
        return strip_png_icc(bytes);
    }
    return {bytes.begin(), bytes.end()};
}

Result<scene::ImageData> decode_image(std::span<const std::byte> encoded, std::string_view name,
                                      const LoadOptions& options) {
    // Only the reader the magic bytes chose may run: never let OIIO try its other readers.
    static std::once_flag once;
    std::call_once(once, [] { OIIO::attribute("try_all_readers", 0); });
    Result<ImageInfo> info = probe_image(encoded);
    if (!info) {
        return ink::error(info.error().kind, fail(name, info.error().message));
    }
    INK_TRY(check_image_limits(*info, options, name));
    const std::vector<std::byte> stripped = strip_color_profiles(encoded);
    const std::span<const std::byte> bytes(stripped);

    const char* format = info->format == ImageFormat::Png ? "png" : "jpeg";
    auto input = OIIO::ImageInput::create(format);
    if (!input || !input->supports("ioproxy")) {
        (void)OIIO::geterror();
        return ink::error(
            ErrorKind::Internal,
            fail(name, std::string("OpenImageIO has no ") + format + " reader with memory input"));
    }
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    if (!input->set_ioproxy(&proxy)) {
        return ink::error(ErrorKind::Internal, fail(name, "OpenImageIO refused the memory reader"));
    }
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1); // glTF colours are not premultiplied
    OIIO::ImageSpec spec;
    if (!input->open(std::string("memory.") + format, spec, config)) {
        return ink::error(ErrorKind::InvalidInput,
                          fail(name, "cannot decode: " + input->geterror()));
    }
    // The decoder's own idea of the size is what it will allocate: check it too.
    const ImageInfo decoded{info->format, static_cast<std::uint32_t>(std::max(spec.width, 0)),
                            static_cast<std::uint32_t>(std::max(spec.height, 0))};
    INK_TRY(check_image_limits(decoded, options, name));
    if (spec.nchannels < 1 || spec.nchannels > 4 || spec.depth != 1) {
        return ink::error(ErrorKind::InvalidInput,
                          fail(name, std::to_string(spec.nchannels) + " channels unsupported"));
    }
    const auto channels = static_cast<std::size_t>(spec.nchannels);
    const std::size_t component = spec.format.size();
    if (spec.format != OIIO::TypeDesc::UINT8 && spec.format != OIIO::TypeDesc::UINT16) {
        return ink::error(
            ErrorKind::InvalidInput,
            fail(name, "pixel type " + std::string(spec.format.c_str()) + " unsupported"));
    }
    scene::ImageData image;
    image.name = std::string(name);
    image.width = decoded.width;
    image.height = decoded.height;
    image.rgba.resize(std::size_t{decoded.width} * decoded.height * 4);

    // Native rows in chunks of about 4 MiB, converted as they come: read_image and
    // read_scanlines in OIIO 2.4 allocate a 64 MiB staging buffer whatever the image size, and
    // a whole 16-bit image would double the peak.
    const std::size_t row_bytes = std::size_t{decoded.width} * channels * component;
    const int rows = static_cast<int>(
        std::clamp<std::size_t>((4u << 20) / row_bytes, 1, static_cast<std::size_t>(spec.height)));
    std::vector<std::uint8_t> raw(row_bytes * static_cast<std::size_t>(rows));
    for (int y0 = 0; y0 < spec.height; y0 += rows) {
        const int y1 = std::min(spec.height, y0 + rows);
        if (!input->read_native_scanlines(0, 0, spec.y + y0, spec.y + y1, 0, 0, spec.nchannels,
                                          raw.data())) {
            return ink::error(ErrorKind::InvalidInput,
                              fail(name, "cannot decode: " + input->geterror()));
        }
        const std::size_t count = std::size_t{decoded.width} * static_cast<std::size_t>(y1 - y0);
        std::uint8_t* out =
            image.rgba.data() + std::size_t{decoded.width} * 4 * static_cast<std::size_t>(y0);
        for (std::size_t i = 0; i < count; ++i) {
            std::uint8_t c[4] = {0, 0, 0, 255};
            for (std::size_t k = 0; k < channels; ++k) {
                const std::uint8_t* v = raw.data() + (i * channels + k) * component;
                if (component == 1) {
                    c[k] = v[0];
                } else {
                    std::uint16_t wide;
                    std::memcpy(&wide, v, 2);
                    c[k] = static_cast<std::uint8_t>((wide * 255u + 32767u) / 65535u);
                }
            }
            std::uint8_t* d = out + i * 4;
            if (channels <= 2) { // grey, grey + alpha
                d[0] = d[1] = d[2] = c[0];
                d[3] = channels == 2 ? c[1] : 255;
            } else {
                std::memcpy(d, c, 4);
            }
        }
    }
    input->close();
    return image;
}

} // namespace ink::assets
