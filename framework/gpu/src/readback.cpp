#include <ink/gpu/readback.hpp>

#include <cstring>

namespace ink::gpu {

HostImage read_buffer_image(Device& device, BufferId buffer, Extent extent, Format format) {
    HostImage out;
    out.width = extent.width;
    out.height = extent.height;
    out.format = format;
    out.bytes.resize(std::size_t{extent.width} * extent.height * format_bytes(format));
    device.invalidate(buffer);
    std::memcpy(out.bytes.data(), device.mapped(buffer), out.bytes.size());
    return out;
}

Result<HostImage> read_image(Device& device, ImageId image) {
    const Extent extent = device.image_extent(image);
    const Format format = device.image_format(image);
    auto buffer =
        device.create_buffer({std::uint64_t{extent.width} * extent.height * format_bytes(format),
                              BUFFER_TRANSFER_DST, MemoryUsage::Readback, "readback"});
    if (!buffer) {
        return buffer.error();
    }
    auto cmd = device.begin_frame();
    if (!cmd) {
        device.destroy(*buffer);
        return cmd.error();
    }
    (*cmd)->copy_image_to_buffer(image, *buffer);
    auto submitted = device.submit_frame();
    device.wait_idle();
    if (!submitted) {
        device.destroy(*buffer);
        return submitted.error();
    }
    HostImage out = read_buffer_image(device, *buffer, extent, format);
    device.destroy(*buffer);
    return out;
}

} // namespace ink::gpu
