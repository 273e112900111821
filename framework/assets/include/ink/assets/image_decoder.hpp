#pragma once
// Untrusted image decoding: PNG and JPEG only, chosen by magic bytes, through OpenImageIO's
// PNG and JPEG readers and no other (Debian's OIIO 2.4.7 has unpatched readers for other
// formats). The header's size is checked against the limits before anything is decoded.

#include <ink/assets/load_options.hpp>
#include <ink/core/result.hpp>
#include <ink/scene/mesh_data.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace ink::assets {

/// Image container formats Inkwell decodes.
enum class ImageFormat : std::uint8_t { Png, Jpeg };

/// What an image header says, read without decoding.
struct ImageInfo {
    ImageFormat format = ImageFormat::Png;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};

/// Reads format (by magic bytes) and size from the header. Unsupported for anything but PNG and
/// JPEG, InvalidInput for a truncated or malformed header.
Result<ImageInfo> probe_image(std::span<const std::byte> bytes);

/// InvalidInput naming the limit when an image of this size breaks max_image_side or
/// max_image_bytes (RGBA8).
Result<void> check_image_limits(const ImageInfo& info, const LoadOptions& options,
                                std::string_view name);

/// The bytes without embedded ICC colour profiles: a JPEG's APP2 "ICC_PROFILE" segments, a
/// PNG's iCCP chunk; anything else unchanged. Textures are sRGB by glTF's rules, so the profiles
/// are unused, and Debian's OpenImageIO 2.4 crashes on some malformed ones (found by the fuzzer:
/// a SEGV in its decode_icc_profile). decode_image() strips them before decoding.
std::vector<std::byte> strip_color_profiles(std::span<const std::byte> bytes);

/// Decodes a PNG or JPEG to RGBA8 after probe_image() and check_image_limits(); `name` goes
/// into the result and into error messages.
Result<scene::ImageData> decode_image(std::span<const std::byte> bytes, std::string_view name,
                                      const LoadOptions& options = {});

} // namespace ink::assets
