#include <ink/core/log.hpp>
#include <ink/gpu/vulkan/context.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>

namespace ink::gpu {
namespace {

constexpr const char* VALIDATION_LAYER = "VK_LAYER_KHRONOS_validation";

std::atomic<std::uint32_t> g_errors{0};
std::atomic<std::uint32_t> g_warnings{0};

bool env_on(const char* name) {
    const char* v = std::getenv(name);
    return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
}

bool has_layer(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, name) == 0;
    });
}

bool has_instance_extension(const char* name) {
    std::uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> exts(count);
    vkEnumerateInstanceExtensionProperties(nullptr, &count, exts.data());
    return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, name) == 0;
    });
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

} // namespace

Result<std::unique_ptr<Context>> Context::create(const ContextOptions& options) {
    std::unique_ptr<Context> ctx(new Context());
    INK_TRY(ctx->create_instance(options));
    if (options.surface_factory) {
        auto surface = options.surface_factory(ctx->m_instance);
        if (!surface) {
            return surface.error();
        }
        ctx->m_surface = *surface;
    }
    INK_TRY(ctx->pick_device(options));
    INK_TRY(ctx->create_device());
    return ctx;
}

Context::~Context() {
    if (m_device != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(m_device);
        vkDestroyDevice(m_device, nullptr);
    }
    if (m_surface != VK_NULL_HANDLE) {
        vkDestroySurfaceKHR(m_instance, m_surface, nullptr);
    }
    if (m_messenger != VK_NULL_HANDLE) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(m_instance, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy != nullptr) {
            destroy(m_instance, m_messenger, nullptr);
        }
    }
    if (m_instance != VK_NULL_HANDLE) {
        vkDestroyInstance(m_instance, nullptr);
    }
}

VKAPI_ATTR VkBool32 VKAPI_CALL Context::on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
    auto* self = static_cast<Context*>(user);
    const char* text = data != nullptr && data->pMessage != nullptr ? data->pMessage : "";
    // The loader reports through the same messenger (e.g. "env var 'VK_INSTANCE_LAYERS' defined
    // and adding layers"): notes about the setup, not validation messages.
    const bool loader = data != nullptr && data->pMessageIdName != nullptr &&
                        std::strcmp(data->pMessageIdName, "Loader Message") == 0;
    if (loader) {
        log::info("vk-loader", "{}", text);
        return VK_FALSE;
    }
    if ((severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) != 0) {
        self->m_errors.fetch_add(1);
        g_errors.fetch_add(1);
        log::error("vk", "{}", text);
    } else if ((severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) != 0) {
        self->m_warnings.fetch_add(1);
        g_warnings.fetch_add(1);
        log::warn("vk", "{}", text);
    } else {
        log::debug("vk", "{}", text);
    }
    if (env_on("INK_VALIDATION_ABORT") &&
        (severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT)) != 0) {
        std::abort();
    }
    return VK_FALSE;
}

Result<void> Context::create_instance(const ContextOptions& options) {
    std::uint32_t loader_version = 0;
    if (vkEnumerateInstanceVersion(&loader_version) != VK_SUCCESS ||
        loader_version < VK_API_VERSION_1_3) {
        return error(ErrorKind::Unsupported, "the Vulkan loader does not support Vulkan 1.3");
    }
    std::vector<const char*> extensions;
    for (const std::string& e : options.instance_extensions) {
        extensions.push_back(e.c_str());
    }
    std::vector<const char*> layers;
    const bool want_validation = options.validation || env_on("INK_VALIDATION");
    if (has_instance_extension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME)) {
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        m_debug_utils = true;
    }
    if (want_validation) {
        if (!has_layer(VALIDATION_LAYER)) {
            return error(ErrorKind::Unsupported,
                         "validation requested but VK_LAYER_KHRONOS_validation is not installed "
                         "(Debian package vulkan-validationlayers)");
        }
        if (!m_debug_utils) {
            return error(ErrorKind::Unsupported,
                         "validation requested but VK_EXT_debug_utils is not available");
        }
        layers.push_back(VALIDATION_LAYER);
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = options.app_name.c_str();
    app.pEngineName = "inkwell";
    app.apiVersion = VK_API_VERSION_1_3;

    VkDebugUtilsMessengerCreateInfoEXT messenger{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messenger.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                            VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messenger.pfnUserCallback = &Context::on_message;
    messenger.pUserData = this;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
    info.ppEnabledLayerNames = layers.data();
    // Also catches messages from vkCreateInstance / vkDestroyInstance themselves.
    if (want_validation) {
        info.pNext = &messenger;
    }
    if (VkResult r = vkCreateInstance(&info, nullptr, &m_instance); r != VK_SUCCESS) {
        if (r == VK_ERROR_INCOMPATIBLE_DRIVER) {
            return error(ErrorKind::Unsupported,
                         "no Vulkan driver found (install mesa-vulkan-drivers for lavapipe)");
        }
        return vk_error(r, "vkCreateInstance");
    }
    if (want_validation) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(m_instance, "vkCreateDebugUtilsMessengerEXT"));
        if (create == nullptr) {
            return error(ErrorKind::Unsupported, "vkCreateDebugUtilsMessengerEXT missing");
        }
        INK_VK_TRY(create(m_instance, &messenger, nullptr, &m_messenger));
    }
    if (m_debug_utils) {
        m_set_name = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(m_instance, "vkSetDebugUtilsObjectNameEXT"));
    }
    return {};
}

Result<void> Context::pick_device(const ContextOptions& options) {
    std::uint32_t count = 0;
    INK_VK_TRY(vkEnumeratePhysicalDevices(m_instance, &count, nullptr));
    if (count == 0) {
        return error(ErrorKind::Unsupported,
                     "no Vulkan device found (install mesa-vulkan-drivers for lavapipe)");
    }
    std::vector<VkPhysicalDevice> devices(count);
    INK_VK_TRY(vkEnumeratePhysicalDevices(m_instance, &count, devices.data()));

    std::string wanted = options.device;
    if (wanted.empty()) {
        if (const char* env = std::getenv("INK_DEVICE")) {
            wanted = env;
        }
    }
    wanted = lower(wanted);

    int best_score = -1;
    std::string rejected;
    for (VkPhysicalDevice pd : devices) {
        VkPhysicalDeviceProperties props{};
        vkGetPhysicalDeviceProperties(pd, &props);
        const std::string name = props.deviceName;
        const bool cpu = props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
        if (wanted == "cpu" || wanted == "lavapipe" || wanted == "llvmpipe") {
            if (!cpu) {
                continue;
            }
        } else if (wanted == "gpu") {
            if (cpu) {
                continue;
            }
        } else if (!wanted.empty() && lower(name).find(wanted) == std::string::npos) {
            continue;
        }
        if (props.apiVersion < VK_API_VERSION_1_3) {
            rejected += " " + name + " (Vulkan < 1.3)";
            continue;
        }
        VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
        VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
        f2.pNext = &f13;
        vkGetPhysicalDeviceFeatures2(pd, &f2);
        if (f13.dynamicRendering == VK_FALSE || f13.synchronization2 == VK_FALSE) {
            rejected += " " + name + " (no dynamic rendering / synchronization2)";
            continue;
        }
        std::uint32_t qcount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &qcount, nullptr);
        std::vector<VkQueueFamilyProperties> families(qcount);
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &qcount, families.data());
        std::optional<std::uint32_t> family;
        for (std::uint32_t i = 0; i < qcount; ++i) {
            if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0) {
                continue;
            }
            if (m_surface != VK_NULL_HANDLE) {
                VkBool32 present = VK_FALSE;
                vkGetPhysicalDeviceSurfaceSupportKHR(pd, i, m_surface, &present);
                if (present == VK_FALSE) {
                    continue;
                }
            }
            family = i;
            break;
        }
        if (!family) {
            rejected += " " + name + " (no graphics queue that can present)";
            continue;
        }
        int score = 1;
        switch (props.deviceType) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            score = 4;
            break;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            score = 3;
            break;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            score = 2;
            break;
        default:
            break;
        }
        if (score > best_score) {
            best_score = score;
            m_physical = pd;
            m_queue_family = *family;
            m_properties = props;
            m_timestamp_valid_bits = families[*family].timestampValidBits;
        }
    }
    if (m_physical == VK_NULL_HANDLE) {
        std::string message = wanted.empty() ? "no usable Vulkan device"
                                             : "no usable Vulkan device matches '" + wanted + "'";
        if (!rejected.empty()) {
            message += "; rejected:" + rejected;
        }
        return error(ErrorKind::Unsupported, message);
    }
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 p2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    p2.pNext = &driver;
    vkGetPhysicalDeviceProperties2(m_physical, &p2);
    m_driver_info = std::string(driver.driverName) + " " + driver.driverInfo;
    if (m_properties.limits.timestampComputeAndGraphics == VK_FALSE) {
        m_timestamp_valid_bits = 0;
    }
    log::info("gpu", "device: {} ({}), Vulkan {}", m_properties.deviceName, m_driver_info,
              api_version_string());
    return {};
}

Result<void> Context::create_device() {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = m_queue_family;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;

    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(m_physical, &supported);
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    f13.dynamicRendering = VK_TRUE;
    f13.synchronization2 = VK_TRUE;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &f13;
    features.features.samplerAnisotropy = supported.samplerAnisotropy;
    features.features.fillModeNonSolid = supported.fillModeNonSolid;
    // Blended objects blend their colour target only while writing normal and id targets.
    features.features.independentBlend = supported.independentBlend;
    m_independent_blend = supported.independentBlend == VK_TRUE;

    std::vector<const char*> extensions;
    if (m_surface != VK_NULL_HANDLE) {
        extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    INK_VK_TRY(vkCreateDevice(m_physical, &info, nullptr, &m_device));
    vkGetDeviceQueue(m_device, m_queue_family, 0, &m_queue);
    return {};
}

std::string Context::api_version_string() const {
    const std::uint32_t v = m_properties.apiVersion;
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
           "." + std::to_string(VK_API_VERSION_PATCH(v));
}

ValidationCounts Context::validation_counts() const {
    return ValidationCounts{m_errors.load(), m_warnings.load()};
}

ValidationCounts Context::process_validation_counts() {
    return ValidationCounts{g_errors.load(), g_warnings.load()};
}

void Context::set_name(VkObjectType type, std::uint64_t handle, const std::string& name) const {
    if (m_set_name == nullptr || m_device == VK_NULL_HANDLE || name.empty()) {
        return;
    }
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name.c_str();
    m_set_name(m_device, &info);
}

} // namespace ink::gpu
