#pragma once
// API-neutral GPU types: what render/ and styles/ use to describe resources without Vulkan.

#include <ink/core/handle.hpp>

#include <cstdint>
#include <string>

namespace ink::gpu {

struct BufferTag;
struct ImageTag;
struct SamplerTag;
struct PipelineTag;
struct DescriptorSetTag;

using BufferId = Handle<BufferTag>;               ///< a GPU buffer owned by the Device
using ImageId = Handle<ImageTag>;                 ///< a GPU image (texture or render target)
using SamplerId = Handle<SamplerTag>;             ///< a sampler
using PipelineId = Handle<PipelineTag>;           ///< a graphics pipeline
using DescriptorSetId = Handle<DescriptorSetTag>; ///< a persistent descriptor set

/// Pixel formats the framework uses.
enum class Format : std::uint8_t {
    Undefined,
    R8Unorm,
    RGBA8Unorm,
    RGBA8Srgb,
    BGRA8Unorm,
    BGRA8Srgb,
    RGBA16Float,
    R32Uint,
    RG32Uint,
    D32Float,
};

/// Bytes per texel of a format (0 for Undefined).
std::uint32_t format_bytes(Format format);
/// Whether a format holds unsigned integers (cleared with LoadOp's clear_uint, never blended).
constexpr bool is_integer(Format format) {
    return format == Format::R32Uint || format == Format::RG32Uint;
}
/// Whether a format is a depth format.
constexpr bool is_depth(Format format) {
    return format == Format::D32Float;
}
/// Whether a format encodes to sRGB on write (and decodes on read).
constexpr bool is_srgb(Format format) {
    return format == Format::RGBA8Srgb || format == Format::BGRA8Srgb;
}
/// A short name ("rgba8", "d32", ...) for logs and reports.
const char* format_name(Format format);

/// What a buffer is used for (bit mask).
enum BufferUsage : std::uint32_t {
    BUFFER_VERTEX = 1u << 0,
    BUFFER_INDEX = 1u << 1,
    BUFFER_UNIFORM = 1u << 2,
    BUFFER_STORAGE = 1u << 3,
    BUFFER_TRANSFER_SRC = 1u << 4,
    BUFFER_TRANSFER_DST = 1u << 5,
};

/// Where a buffer lives.
enum class MemoryUsage : std::uint8_t {
    GpuOnly,  ///< device-local; filled through staging uploads
    Upload,   ///< host-visible, persistently mapped, written by the CPU each frame
    Readback, ///< host-visible and cached, read by the CPU after the GPU wrote it
};

/// Creation parameters of a buffer.
struct BufferDesc {
    std::uint64_t size = 0;
    std::uint32_t usage = 0; ///< BufferUsage bits
    MemoryUsage memory = MemoryUsage::GpuOnly;
    std::string name;
};

/// What an image is used for (bit mask).
enum ImageUsage : std::uint32_t {
    IMAGE_SAMPLED = 1u << 0,
    IMAGE_COLOR_ATTACHMENT = 1u << 1,
    IMAGE_DEPTH_ATTACHMENT = 1u << 2,
    IMAGE_TRANSFER_SRC = 1u << 3,
    IMAGE_TRANSFER_DST = 1u << 4,
};

/// Creation parameters of a 2D image or 2D image array.
struct ImageDesc {
    std::uint32_t width = 1;
    std::uint32_t height = 1;
    std::uint32_t layers = 1; ///< > 1: sampled as a 2D array
    std::uint32_t mips = 1;   ///< 0: a full mip chain
    Format format = Format::RGBA8Unorm;
    std::uint32_t usage = IMAGE_SAMPLED;
    std::string name;
};

/// Texture filtering and addressing.
struct SamplerDesc {
    enum class Filter : std::uint8_t { Nearest, Linear };
    enum class Wrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };
    Filter mag = Filter::Linear;
    Filter min = Filter::Linear;
    Filter mip = Filter::Linear;
    Wrap wrap_u = Wrap::Repeat;
    Wrap wrap_v = Wrap::Repeat;
    float max_anisotropy = 1.0f;
    friend bool operator==(const SamplerDesc&, const SamplerDesc&) = default;
};

/// Index element type.
enum class IndexType : std::uint8_t { U16, U32 };

/// Width and height in pixels.
struct Extent {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    friend bool operator==(const Extent&, const Extent&) = default;
};

} // namespace ink::gpu
