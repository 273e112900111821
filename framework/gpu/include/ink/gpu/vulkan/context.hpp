#pragma once
// Instance, debug messenger, physical device choice, logical device and queue.

#include <ink/core/result.hpp>
#include <ink/gpu/vulkan/vk.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ink::gpu {

/// Creates a presentation surface for an instance (supplied by the window code).
using SurfaceFactory = std::function<Result<VkSurfaceKHR>(VkInstance)>;

/// How to create a Context.
struct ContextOptions {
    std::string app_name = "inkwell";
    /// Khronos validation layer with the debug-utils messenger; INK_VALIDATION=1 forces it on.
    bool validation = false;
    /// Which device: "" (auto: a real GPU when present, else lavapipe), "cpu"/"lavapipe",
    /// "gpu", or a substring of the device name. INK_DEVICE overrides when this is empty.
    std::string device;
    /// Instance extensions the window system needs (from GLFW).
    std::vector<std::string> instance_extensions;
    /// Set for windowed use: the surface is created before the device is chosen, so the
    /// chosen queue can present to it.
    SurfaceFactory surface_factory;
};

/// Validation messages seen so far, by severity (warnings and errors fail tests).
struct ValidationCounts {
    std::uint32_t errors = 0;
    std::uint32_t warnings = 0;
    [[nodiscard]] std::uint32_t total() const { return errors + warnings; }
};

/// The Vulkan instance and device. Not movable: other objects keep a reference to it.
class Context {
  public:
    /// Creates the instance and device; errors name what is missing (no device, no 1.3, ...).
    static Result<std::unique_ptr<Context>> create(const ContextOptions& options);
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    ~Context();

    [[nodiscard]] VkInstance instance() const { return m_instance; }
    [[nodiscard]] VkPhysicalDevice physical() const { return m_physical; }
    [[nodiscard]] VkDevice device() const { return m_device; }
    [[nodiscard]] VkQueue queue() const { return m_queue; }
    [[nodiscard]] std::uint32_t queue_family() const { return m_queue_family; }
    [[nodiscard]] VkSurfaceKHR surface() const { return m_surface; }
    [[nodiscard]] const VkPhysicalDeviceProperties& properties() const { return m_properties; }
    /// Device name, driver name + info, and API version for reports.
    [[nodiscard]] std::string device_name() const { return m_properties.deviceName; }
    [[nodiscard]] std::string driver_info() const { return m_driver_info; }
    [[nodiscard]] std::string api_version_string() const;
    [[nodiscard]] bool is_cpu_device() const {
        return m_properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    }
    /// Whether the graphics queue supports timestamps (timestampValidBits > 0).
    [[nodiscard]] bool timestamps_supported() const { return m_timestamp_valid_bits > 0; }
    [[nodiscard]] std::uint32_t timestamp_valid_bits() const { return m_timestamp_valid_bits; }
    /// Nanoseconds per timestamp tick.
    [[nodiscard]] float timestamp_period() const { return m_properties.limits.timestampPeriod; }

    /// Whether attachments of one pipeline may blend differently (independentBlend).
    [[nodiscard]] bool independent_blend() const { return m_independent_blend; }
    [[nodiscard]] bool validation_enabled() const { return m_messenger != VK_NULL_HANDLE; }
    /// Validation warnings and errors received so far.
    [[nodiscard]] ValidationCounts validation_counts() const;
    /// Validation warnings and errors received by every Context of this process, including
    /// messages raised while a Context was being destroyed.
    static ValidationCounts process_validation_counts();

    /// Gives a Vulkan object a name for validation messages and debuggers (no-op without
    /// debug utils).
    void set_name(VkObjectType type, std::uint64_t handle, const std::string& name) const;
    template <class T>
    void set_name(VkObjectType type, T handle, const std::string& name) const {
        set_name(type, reinterpret_cast<std::uint64_t>(handle), name);
    }

  private:
    Context() = default;
    Result<void> create_instance(const ContextOptions& options);
    Result<void> pick_device(const ContextOptions& options);
    Result<void> create_device();
    static VKAPI_ATTR VkBool32 VKAPI_CALL on_message(
        VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT types,
        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    VkInstance m_instance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT m_messenger = VK_NULL_HANDLE;
    VkSurfaceKHR m_surface = VK_NULL_HANDLE;
    VkPhysicalDevice m_physical = VK_NULL_HANDLE;
    VkDevice m_device = VK_NULL_HANDLE;
    VkQueue m_queue = VK_NULL_HANDLE;
    std::uint32_t m_queue_family = 0;
    std::uint32_t m_timestamp_valid_bits = 0;
    VkPhysicalDeviceProperties m_properties{};
    std::string m_driver_info;
    bool m_debug_utils = false;
    bool m_independent_blend = false;
    PFN_vkSetDebugUtilsObjectNameEXT m_set_name = nullptr;
    std::atomic<std::uint32_t> m_errors{0};
    std::atomic<std::uint32_t> m_warnings{0};
};

} // namespace ink::gpu
