#pragma once
// Presenters: where a frame goes. The renderer draws into the image a presenter hands out and
// does not know whether it is a swapchain image (window) or an offscreen target (headless).

#include <ink/core/result.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/readback.hpp>
#include <ink/gpu/types.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace ink::gpu {

/// The image to draw into this frame.
struct PresentTarget {
    ImageId image;
    Extent extent;
    Format format = Format::Undefined;
};

/// A destination for frames. Use: device.begin_frame(); acquire(); record; present().
class Presenter {
  public:
    virtual ~Presenter() = default;
    /// The image for this frame, or nothing when there is nowhere to draw (minimised window,
    /// swapchain just recreated): then call device.abandon_frame().
    virtual Result<std::optional<PresentTarget>> acquire() = 0;
    /// Submits the recorded frame and shows it (or keeps it for readback).
    virtual Result<void> present() = 0;
    /// Current size in pixels (0 x 0 while minimised).
    [[nodiscard]] virtual Extent extent() const = 0;
    [[nodiscard]] virtual Format format() const = 0;
    /// The output was resized (window size, or a new headless resolution).
    virtual Result<void> resize(Extent extent) = 0;
};

/// Headless presenter: renders into an offscreen image; frames can be read back.
class OffscreenPresenter final : public Presenter {
  public:
    OffscreenPresenter(Device& device, Extent extent, Format format = Format::RGBA8Unorm);
    ~OffscreenPresenter() override;
    Result<std::optional<PresentTarget>> acquire() override;
    Result<void> present() override;
    [[nodiscard]] Extent extent() const override { return m_extent; }
    [[nodiscard]] Format format() const override { return m_format; }
    Result<void> resize(Extent extent) override;

    /// Copies the next presented frame to host memory (no stall: read it with take_readback()
    /// once its frame completed, e.g. after Device::wait_idle()).
    void request_readback() { m_readback_requested = true; }
    /// The last read-back frame, when its copy has completed.
    std::optional<HostImage> take_readback();
    /// Renders into and returns the offscreen image (for tests).
    [[nodiscard]] ImageId image() const { return m_image; }

  private:
    Result<void> create_image();
    Device& m_device;
    Extent m_extent;
    Format m_format;
    ImageId m_image;
    std::vector<BufferId> m_readback; ///< one per frame slot
    std::optional<std::uint64_t> m_readback_serial;
    std::uint32_t m_readback_slot = 0;
    Extent m_readback_extent;
    bool m_readback_requested = false;
};

/// Supplies the window's framebuffer size in pixels (0 x 0 when minimised).
using FramebufferSizeFn = std::function<Extent()>;

/// Window presenter over the Context's surface: a swapchain recreated on resize,
/// VK_ERROR_OUT_OF_DATE_KHR and VK_SUBOPTIMAL_KHR; frames are skipped while minimised.
class SwapchainPresenter final : public Presenter {
  public:
    /// vsync: FIFO present mode; otherwise MAILBOX or IMMEDIATE when available.
    static Result<std::unique_ptr<SwapchainPresenter>> create(Device& device,
                                                              FramebufferSizeFn size, bool vsync);
    ~SwapchainPresenter() override;
    Result<std::optional<PresentTarget>> acquire() override;
    Result<void> present() override;
    [[nodiscard]] Extent extent() const override { return m_extent; }
    [[nodiscard]] Format format() const override { return m_format; }
    Result<void> resize(Extent extent) override;
    /// Number of times the swapchain was (re)created.
    [[nodiscard]] std::uint32_t generation() const { return m_generation; }

  private:
    struct State;
    SwapchainPresenter(Device& device, FramebufferSizeFn size, bool vsync);
    Result<void> recreate();
    Device& m_device;
    FramebufferSizeFn m_size;
    bool m_vsync;
    Extent m_extent;
    Format m_format = Format::Undefined;
    std::uint32_t m_generation = 0;
    bool m_dirty = false;
    std::unique_ptr<State> m_state;
};

} // namespace ink::gpu
