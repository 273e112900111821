#pragma once
// A GLFW window for Vulkan (no client API) and its input. Knows nothing of Vulkan itself: the
// gpu module creates the surface from native_handle().

#include <ink/core/result.hpp>
#include <ink/platform/input.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace ink::platform {

/// Window creation parameters.
struct WindowOptions {
    std::string title = "Inkwell";
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    bool resizable = true;
    bool visible = true;
};

/// A desktop window. One GLFW instance is shared by all windows of the process.
class Window {
  public:
    /// Opens a window; fails with a clear error when there is no display.
    static Result<std::unique_ptr<Window>> create(const WindowOptions& options);
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
    ~Window();

    /// Processes window-system events and refreshes input(); call once per frame.
    void poll();
    /// Blocks until an event arrives (used while minimised, so the loop does not spin).
    void wait_events(double timeout_seconds);
    [[nodiscard]] bool should_close() const;
    void request_close();

    /// Framebuffer size in pixels (0 x 0 while minimised).
    [[nodiscard]] std::uint32_t framebuffer_width() const;
    [[nodiscard]] std::uint32_t framebuffer_height() const;
    [[nodiscard]] bool minimized() const;

    void set_size(std::uint32_t width, std::uint32_t height);
    void minimize();
    void restore();
    void set_title(const std::string& title);
    /// Hides the cursor and reports relative mouse motion (mouse look).
    void capture_mouse(bool capture);

    [[nodiscard]] const InputState& input() const { return m_input; }
    /// The GLFWwindow*, for the gpu module's surface creation.
    [[nodiscard]] void* native_handle() const { return m_window; }

  private:
    Window() = default;
    void* m_window = nullptr;
    InputState m_input;
    double m_last_x = 0.0;
    double m_last_y = 0.0;
    bool m_have_cursor = false;
};

/// Whether a display is available (DISPLAY or WAYLAND_DISPLAY set).
bool display_available();

} // namespace ink::platform
