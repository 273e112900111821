#pragma once
// Reading an image back to host memory outside the frame loop (screenshots, tests, tools).

#include <ink/core/result.hpp>
#include <ink/gpu/device.hpp>

#include <cstdint>
#include <vector>

namespace ink::gpu {

/// Pixels of mip 0, layer 0 as tightly packed rows (format_bytes(format) per texel).
struct HostImage {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    Format format = Format::Undefined;
    std::vector<std::uint8_t> bytes;
};

/// Copies an image to the host in a frame of its own and waits for it (not for the frame loop;
/// the per-frame path records copy_image_to_buffer into its own frame instead).
Result<HostImage> read_image(Device& device, ImageId image);

/// Reads a Readback buffer filled by copy_image_to_buffer once its frame has completed.
HostImage read_buffer_image(Device& device, BufferId buffer, Extent extent, Format format);

} // namespace ink::gpu
