#include <ink/assets/image_decoder.hpp>
#include <ink/test/gltf_writer.hpp>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sys/resource.h>

namespace {

using namespace ink;
using namespace ink::assets;
namespace fs = std::filesystem;

std::span<const std::byte> as_bytes(const std::vector<std::uint8_t>& v) {
    return std::as_bytes(std::span(v));
}

std::vector<std::uint8_t> read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// Writes an image with OpenImageIO's writer (a reference encoder) and returns the file bytes.
template <class T>
std::vector<std::uint8_t> encode_with_oiio(const fs::path& path, int width, int height,
                                           int channels, const std::vector<T>& pixels) {
    const OIIO::TypeDesc type = sizeof(T) == 1 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16;
    auto out = OIIO::ImageOutput::create(path.string());
    EXPECT_TRUE(out);
    OIIO::ImageSpec spec(width, height, channels, type);
    EXPECT_TRUE(out->open(path.string(), spec));
    EXPECT_TRUE(out->write_image(type, pixels.data()));
    out->close();
    return read_all(path);
}

long max_rss_kb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

TEST(ImageDecoder, DecodesPngToRgba) {
    const auto png = fixtures::make_png(3, 2, {10, 20, 30, 40});
    Result<scene::ImageData> image = decode_image(as_bytes(png), "red.png");
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_EQ(image->width, 3u);
    EXPECT_EQ(image->height, 2u);
    ASSERT_EQ(image->rgba.size(), 3u * 2u * 4u);
    // Straight (not premultiplied) alpha, as glTF stores it.
    EXPECT_EQ(image->rgba[0], 10);
    EXPECT_EQ(image->rgba[1], 20);
    EXPECT_EQ(image->rgba[2], 30);
    EXPECT_EQ(image->rgba[3], 40);
}

TEST(ImageDecoder, ExpandsGreyAndDecodesJpeg) {
    fixtures::TempDir dir;
    const std::vector<std::uint8_t> grey(4 * 4, 200);
    Result<scene::ImageData> g =
        decode_image(as_bytes(encode_with_oiio(dir / "g.png", 4, 4, 1, grey)), "g");
    ASSERT_TRUE(g) << g.error().message;
    EXPECT_EQ(g->rgba[0], 200);
    EXPECT_EQ(g->rgba[2], 200);
    EXPECT_EQ(g->rgba[3], 255);

    // 16-bit grey + alpha converts to 8 bits per channel.
    const std::vector<std::uint16_t> wide = {65535, 32896, 0, 65535, 257, 0, 65535, 65535};
    Result<scene::ImageData> w =
        decode_image(as_bytes(encode_with_oiio(dir / "w.png", 2, 2, 2, wide)), "w");
    ASSERT_TRUE(w) << w.error().message;
    EXPECT_EQ(w->rgba[0], 255);
    EXPECT_EQ(w->rgba[2], 255);
    EXPECT_EQ(w->rgba[3], 128);
    EXPECT_EQ(w->rgba[4], 0);
    EXPECT_EQ(w->rgba[7], 255);
    EXPECT_EQ(w->rgba[8], 1);
    EXPECT_EQ(w->rgba[11], 0);

    std::vector<std::uint8_t> rgb(16 * 8 * 3);
    for (std::size_t i = 0; i < rgb.size(); i += 3) {
        rgb[i] = 0;
        rgb[i + 1] = 255;
        rgb[i + 2] = 255;
    }
    const auto jpeg = encode_with_oiio(dir / "c.jpg", 16, 8, 3, rgb);
    Result<ImageInfo> info = probe_image(as_bytes(jpeg));
    ASSERT_TRUE(info) << info.error().message;
    EXPECT_EQ(info->format, ImageFormat::Jpeg);
    EXPECT_EQ(info->width, 16u);
    EXPECT_EQ(info->height, 8u);
    Result<scene::ImageData> c = decode_image(as_bytes(jpeg), "c.jpg");
    ASSERT_TRUE(c) << c.error().message;
    EXPECT_LT(c->rgba[0], 16);
    EXPECT_GT(c->rgba[1], 240);
    EXPECT_EQ(c->rgba[3], 255);
}

TEST(ImageDecoder, OnlyPngAndJpegMagicIsDecoded) {
    // Headers of formats whose Debian 12 OpenImageIO readers have unpatched bugs.
    const std::vector<std::vector<std::uint8_t>> others = {
        {'B', 'M', 0x46, 0, 0, 0, 0, 0, 0, 0, 0x36, 0, 0, 0, 0x28, 0, 0, 0}, // BMP
        {'I', 'I', 42, 0, 8, 0, 0, 0, 0, 0, 0, 0},                           // TIFF
        {0, 0, 1, 0, 1, 0, 16, 16, 0, 0, 1, 0, 32, 0},                       // ICO
        {0, 0, 0, 0x18, 'f', 't', 'y', 'p', 'h', 'e', 'i', 'c', 0, 0, 0, 0}, // HEIC
        {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 4, 0, 32, 8},             // TGA
    };
    for (const auto& bytes : others) {
        Result<scene::ImageData> image = decode_image(as_bytes(bytes), "evil.png");
        ASSERT_FALSE(image);
        EXPECT_EQ(image.error().kind, ErrorKind::Unsupported) << image.error().message;
    }
    // The reader chosen by magic bytes is the only one OpenImageIO may try.
    EXPECT_EQ(OIIO::get_int_attribute("try_all_readers", 1), 0);
}

TEST(ImageDecoder, DecompressionBombIsRefusedBeforeDecoding) {
    // ~1 MB of PNG that decodes to 16384 x 16384 RGBA = 1 GiB.
    const auto& bomb = fixtures::png_bomb();
    ASSERT_LT(bomb.size(), 2u << 20);
    const long rss_before = max_rss_kb();
    const auto start = std::chrono::steady_clock::now();
    Result<scene::ImageData> image = decode_image(as_bytes(bomb), "bomb.png");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(image);
    EXPECT_EQ(image.error().kind, ErrorKind::InvalidInput);
    EXPECT_NE(image.error().message.find("limit"), std::string::npos) << image.error().message;
    EXPECT_LT(seconds, 1.0);                         // nothing was inflated
    EXPECT_LT(max_rss_kb() - rss_before, 64 * 1024); // and nothing near 1 GiB allocated
}

TEST(ImageDecoder, SideLimitAndTruncatedData) {
    LoadOptions small;
    small.max_image_side = 64;
    const auto wide = fixtures::make_png(65, 1);
    Result<scene::ImageData> too_wide = decode_image(as_bytes(wide), "wide.png", small);
    ASSERT_FALSE(too_wide);
    EXPECT_EQ(too_wide.error().kind, ErrorKind::InvalidInput);

    auto truncated = fixtures::make_png(32, 32, {1, 2, 3, 4}, 0);
    truncated.resize(truncated.size() / 2);
    Result<scene::ImageData> cut = decode_image(as_bytes(truncated), "cut.png");
    ASSERT_FALSE(cut);
    EXPECT_EQ(cut.error().kind, ErrorKind::InvalidInput);

    const std::vector<std::uint8_t> header_only = {0xFF, 0xD8, 0xFF};
    EXPECT_FALSE(probe_image(as_bytes(header_only)));
}

} // namespace

namespace {

// `bytes` with `segment` inserted after the first `at` bytes.
std::vector<std::uint8_t> insert_at(std::vector<std::uint8_t> bytes, std::size_t at,
                                    const std::vector<std::uint8_t>& segment) {
    bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(at), segment.begin(), segment.end());
    return bytes;
}

std::vector<std::uint8_t> as_u8(const std::vector<std::byte>& b) {
    std::vector<std::uint8_t> out;
    for (const std::byte x : b) {
        out.push_back(static_cast<std::uint8_t>(x));
    }
    return out;
}

} // namespace

// The fuzzer's one-hour run found Debian's OpenImageIO 2.4 crashing (SEGV in decode_icc_profile)
// on a JPEG texture with a malformed ICC profile. Profiles are stripped before decoding: a JPEG's
// APP2 ICC_PROFILE segment and a PNG's iCCP chunk go, everything else stays, and the image still
// decodes to the same pixels.
TEST(ImageDecoder, ColourProfilesAreStrippedBeforeDecoding) {
    fixtures::TempDir dir;
    const std::vector<std::uint8_t> rgb(8 * 8 * 3, 90);
    const std::vector<std::uint8_t> jpeg = encode_with_oiio(dir / "p.jpg", 8, 8, 3, rgb);
    // A bogus profile: header claims 0x7fffffff tags.
    std::vector<std::uint8_t> icc = {0xFF, 0xE2, 0x00, 0x00};
    for (const char c : std::string("ICC_PROFILE")) {
        icc.push_back(static_cast<std::uint8_t>(c));
    }
    icc.insert(icc.end(), {0, 1, 1});
    icc.resize(icc.size() + 132, 0xFF);
    icc[2] = static_cast<std::uint8_t>((icc.size() - 2) >> 8);
    icc[3] = static_cast<std::uint8_t>(icc.size() - 2);
    const std::vector<std::uint8_t> with_icc = insert_at(jpeg, 2, icc);
    EXPECT_EQ(as_u8(strip_color_profiles(as_bytes(with_icc))), jpeg);
    Result<scene::ImageData> decoded = decode_image(as_bytes(with_icc), "icc.jpg");
    ASSERT_TRUE(decoded) << decoded.error().message;
    Result<scene::ImageData> plain = decode_image(as_bytes(jpeg), "plain.jpg");
    ASSERT_TRUE(plain) << plain.error().message;
    EXPECT_EQ(decoded->rgba, plain->rgba);

    const auto png = fixtures::make_png(2, 2, {1, 2, 3, 4});
    std::vector<std::uint8_t> iccp = {0, 0, 0, 4, 'i', 'C', 'C', 'P', 'x', 0, 0, 0, 9, 9, 9, 9};
    const std::vector<std::uint8_t> png_icc = insert_at(png, 8 + 25, iccp); // after IHDR
    EXPECT_EQ(as_u8(strip_color_profiles(as_bytes(png_icc))), png);
    // Not an image: unchanged.
    const std::vector<std::uint8_t> text = {'h', 'i'};
    EXPECT_EQ(as_u8(strip_color_profiles(as_bytes(text))), text);
}
