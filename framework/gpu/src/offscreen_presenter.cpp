#include <ink/core/check.hpp>
#include <ink/gpu/presenter.hpp>

namespace ink::gpu {

OffscreenPresenter::OffscreenPresenter(Device& device, Extent extent, Format format)
    : m_device(device), m_extent(extent), m_format(format) {
    INK_CHECK(create_image().ok(), "cannot create the offscreen target");
}

OffscreenPresenter::~OffscreenPresenter() {
    m_device.wait_idle();
    m_device.destroy(m_image);
    for (BufferId b : m_readback) {
        m_device.destroy(b);
    }
}

Result<void> OffscreenPresenter::create_image() {
    auto image = m_device.create_image({m_extent.width, m_extent.height, 1, 1, m_format,
                                        IMAGE_COLOR_ATTACHMENT | IMAGE_TRANSFER_SRC | IMAGE_SAMPLED,
                                        "offscreen output"});
    if (!image) {
        return image.error();
    }
    m_image = *image;
    for (BufferId b : m_readback) {
        m_device.destroy(b);
    }
    m_readback.clear();
    m_readback_serial.reset();
    return {};
}

Result<std::optional<PresentTarget>> OffscreenPresenter::acquire() {
    return std::optional<PresentTarget>(PresentTarget{m_image, m_extent, m_format});
}

Result<void> OffscreenPresenter::present() {
    if (m_readback_requested) {
        m_readback_requested = false;
        if (m_readback.empty()) {
            for (std::uint32_t i = 0; i < FRAMES_IN_FLIGHT; ++i) {
                auto b = m_device.create_buffer(
                    {std::uint64_t{m_extent.width} * m_extent.height * format_bytes(m_format),
                     BUFFER_TRANSFER_DST, MemoryUsage::Readback, "offscreen readback"});
                if (!b) {
                    return b.error();
                }
                m_readback.push_back(*b);
            }
        }
        // The frame is still open: record the copy at its end.
        auto* cmd = m_device.current_commands();
        const std::uint32_t slot = m_device.frame_slot();
        cmd->copy_image_to_buffer(m_image, m_readback[slot]);
        m_readback_serial = m_device.frame_serial();
        m_readback_slot = slot;
        m_readback_extent = m_extent;
    }
    return m_device.submit_frame();
}

std::optional<HostImage> OffscreenPresenter::take_readback() {
    if (!m_readback_serial || !m_device.frame_completed(*m_readback_serial)) {
        return std::nullopt;
    }
    m_readback_serial.reset();
    return read_buffer_image(m_device, m_readback[m_readback_slot], m_readback_extent, m_format);
}

Result<void> OffscreenPresenter::resize(Extent extent) {
    if (extent == m_extent) {
        return {};
    }
    m_device.destroy(m_image);
    m_extent = extent;
    return create_image();
}

} // namespace ink::gpu
