#include <ink/core/log.hpp>
#include <ink/platform/window.hpp>

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <iterator>

namespace ink::platform {
namespace {

int g_windows = 0;
std::string g_last_error;

void on_error(int code, const char* text) {
    g_last_error = text != nullptr ? text : "";
    log::debug("platform", "glfw error {}: {}", code, g_last_error);
}

// Stands for GLFW_MOUSE_BUTTON_LEFT in KEY_CODES (mouse buttons are read apart from keys).
constexpr int MOUSE_LEFT = -1;

constexpr int KEY_CODES[static_cast<std::size_t>(Key::Count)] = {
    GLFW_KEY_W,    GLFW_KEY_A,     GLFW_KEY_S,          GLFW_KEY_D,      GLFW_KEY_Q,
    GLFW_KEY_E,    GLFW_KEY_SPACE, GLFW_KEY_LEFT_SHIFT, GLFW_KEY_ESCAPE, GLFW_KEY_F1,
    GLFW_KEY_F2,   GLFW_KEY_F3,    GLFW_KEY_TAB,        GLFW_KEY_UP,     GLFW_KEY_DOWN,
    GLFW_KEY_LEFT, GLFW_KEY_RIGHT, GLFW_KEY_1,          GLFW_KEY_2,      GLFW_KEY_3,
    GLFW_KEY_4,    GLFW_KEY_5,     GLFW_KEY_6,          GLFW_KEY_7,      GLFW_KEY_8,
    GLFW_KEY_9,    GLFW_KEY_0,     GLFW_KEY_H,          GLFW_KEY_O,      MOUSE_LEFT};

GLFWwindow* glfw(void* w) {
    return static_cast<GLFWwindow*>(w);
}

} // namespace

bool display_available() {
    const char* x = std::getenv("DISPLAY");
    const char* wl = std::getenv("WAYLAND_DISPLAY");
    return (x != nullptr && *x != '\0') || (wl != nullptr && *wl != '\0');
}

Result<std::unique_ptr<Window>> Window::create(const WindowOptions& options) {
    if (!display_available()) {
        return error(ErrorKind::Unsupported, "no display (DISPLAY is not set); run headless");
    }
    if (g_windows == 0) {
        glfwSetErrorCallback(&on_error);
        if (glfwInit() != GLFW_TRUE) {
            return error(ErrorKind::Unsupported, "cannot initialise GLFW: " + g_last_error);
        }
    }
    if (glfwVulkanSupported() != GLFW_TRUE) {
        if (g_windows == 0) {
            glfwTerminate();
        }
        return error(ErrorKind::Unsupported, "GLFW finds no Vulkan loader for windows");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, options.resizable ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* handle =
        glfwCreateWindow(static_cast<int>(options.width), static_cast<int>(options.height),
                         options.title.c_str(), nullptr, nullptr);
    if (handle == nullptr) {
        if (g_windows == 0) {
            glfwTerminate();
        }
        return error(ErrorKind::Unsupported, "cannot create a window: " + g_last_error);
    }
    ++g_windows;
    std::unique_ptr<Window> window(new Window());
    window->m_window = handle;
    return window;
}

Window::~Window() {
    if (m_window != nullptr) {
        glfwDestroyWindow(glfw(m_window));
        if (--g_windows == 0) {
            glfwTerminate();
        }
    }
}

void Window::poll() {
    glfwPollEvents();
    GLFWwindow* w = glfw(m_window);
    for (std::size_t i = 0; i < std::size(KEY_CODES); ++i) {
        const bool down = KEY_CODES[i] == MOUSE_LEFT
                              ? glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS
                              : glfwGetKey(w, KEY_CODES[i]) == GLFW_PRESS;
        m_input.pressed[i] = down && !m_input.down[i];
        m_input.down[i] = down;
    }
    double x = 0.0;
    double y = 0.0;
    glfwGetCursorPos(w, &x, &y);
    if (m_have_cursor && m_input.mouse_captured) {
        m_input.mouse_delta = {static_cast<float>(x - m_last_x), static_cast<float>(y - m_last_y)};
    } else {
        m_input.mouse_delta = {0.0f, 0.0f};
    }
    m_last_x = x;
    m_last_y = y;
    m_have_cursor = true;
    m_input.quit_requested = glfwWindowShouldClose(w) == GLFW_TRUE;
}

void Window::wait_events(double timeout_seconds) {
    glfwWaitEventsTimeout(timeout_seconds);
}

bool Window::should_close() const {
    return glfwWindowShouldClose(glfw(m_window)) == GLFW_TRUE;
}

void Window::request_close() {
    glfwSetWindowShouldClose(glfw(m_window), GLFW_TRUE);
}

std::uint32_t Window::framebuffer_width() const {
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(glfw(m_window), &w, &h);
    return static_cast<std::uint32_t>(w);
}

std::uint32_t Window::framebuffer_height() const {
    int w = 0;
    int h = 0;
    glfwGetFramebufferSize(glfw(m_window), &w, &h);
    return static_cast<std::uint32_t>(h);
}

bool Window::minimized() const {
    return glfwGetWindowAttrib(glfw(m_window), GLFW_ICONIFIED) == GLFW_TRUE ||
           framebuffer_width() == 0 || framebuffer_height() == 0;
}

void Window::set_size(std::uint32_t width, std::uint32_t height) {
    glfwSetWindowSize(glfw(m_window), static_cast<int>(width), static_cast<int>(height));
}

void Window::minimize() {
    glfwIconifyWindow(glfw(m_window));
}

void Window::restore() {
    glfwRestoreWindow(glfw(m_window));
}

void Window::set_title(const std::string& title) {
    glfwSetWindowTitle(glfw(m_window), title.c_str());
}

void Window::capture_mouse(bool capture) {
    glfwSetInputMode(glfw(m_window), GLFW_CURSOR,
                     capture ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
    m_input.mouse_captured = capture;
    m_have_cursor = false;
}

} // namespace ink::platform
