#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/gpu/presenter.hpp>
#include <ink/gpu/vulkan/device_impl.hpp>

#include <algorithm>

namespace ink::gpu {

struct SwapchainPresenter::State {
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
    std::vector<ImageId> images;
    std::vector<OwnedSemaphore> render_done; ///< per swapchain image (presentation waits on it)
    std::array<OwnedSemaphore, FRAMES_IN_FLIGHT> acquired; ///< per frame slot
    std::uint32_t image_index = 0;
    bool holding_image = false;
};

SwapchainPresenter::SwapchainPresenter(Device& device, FramebufferSizeFn size, bool vsync)
    : m_device(device), m_size(std::move(size)), m_vsync(vsync),
      m_state(std::make_unique<State>()) {}

Result<std::unique_ptr<SwapchainPresenter>>
SwapchainPresenter::create(Device& device, FramebufferSizeFn size, bool vsync) {
    DeviceImpl& d = device.impl();
    if (d.context->surface() == VK_NULL_HANDLE) {
        return error(ErrorKind::Internal, "SwapchainPresenter needs a Context with a surface");
    }
    std::unique_ptr<SwapchainPresenter> p(new SwapchainPresenter(device, std::move(size), vsync));
    for (OwnedSemaphore& s : p->m_state->acquired) {
        VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore raw = VK_NULL_HANDLE;
        INK_VK_TRY(vkCreateSemaphore(d.device, &info, nullptr, &raw));
        s = OwnedSemaphore(d.device, raw);
    }
    INK_TRY(p->recreate());
    return p;
}

SwapchainPresenter::~SwapchainPresenter() {
    DeviceImpl& d = m_device.impl();
    vkDeviceWaitIdle(d.device);
    for (ImageId id : m_state->images) {
        d.remove_external_image(id);
    }
    if (m_state->swapchain != VK_NULL_HANDLE) {
        vkDestroySwapchainKHR(d.device, m_state->swapchain, nullptr);
    }
}

Result<void> SwapchainPresenter::recreate() {
    DeviceImpl& d = m_device.impl();
    const VkPhysicalDevice pd = d.context->physical();
    const VkSurfaceKHR surface = d.context->surface();
    VkSurfaceCapabilitiesKHR caps{};
    INK_VK_TRY(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface, &caps));
    Extent extent = m_size ? m_size() : Extent{};
    if (caps.currentExtent.width != UINT32_MAX) {
        extent = {caps.currentExtent.width, caps.currentExtent.height};
    }
    extent.width = std::clamp(extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height =
        std::clamp(extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    m_dirty = false;
    if (extent.width == 0 || extent.height == 0) {
        m_extent = {0, 0}; // minimised: keep the old swapchain, draw nothing
        return {};
    }
    // Resize and teardown are the only places the frame loop may wait for the device.
    INK_VK_TRY(vkDeviceWaitIdle(d.device));

    std::uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface, &count, formats.data());
    if (formats.empty()) {
        return error(ErrorKind::Unsupported, "the window surface reports no formats");
    }
    VkSurfaceFormatKHR chosen = formats[0];
    // UNORM first: the scene colour is already display-referred (sRGB-encoded).
    for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM,
                          VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R8G8B8A8_SRGB}) {
        auto it = std::find_if(formats.begin(), formats.end(), [&](const VkSurfaceFormatKHR& f) {
            return f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
        });
        if (it != formats.end()) {
            chosen = *it;
            break;
        }
    }
    if (from_vk(chosen.format) == Format::Undefined) {
        return error(ErrorKind::Unsupported, "no 8-bit RGBA/BGRA surface format");
    }
    vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &count, nullptr);
    std::vector<VkPresentModeKHR> modes(count);
    vkGetPhysicalDeviceSurfacePresentModesKHR(pd, surface, &count, modes.data());
    VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
    if (!m_vsync) {
        for (VkPresentModeKHR want : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
            if (std::find(modes.begin(), modes.end(), want) != modes.end()) {
                mode = want;
                break;
            }
        }
    }
    std::uint32_t images = std::max(caps.minImageCount + 1, 3u);
    if (caps.maxImageCount != 0) {
        images = std::min(images, caps.maxImageCount);
    }
    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface;
    info.minImageCount = images;
    info.imageFormat = chosen.format;
    info.imageColorSpace = chosen.colorSpace;
    info.imageExtent = {extent.width, extent.height};
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) {
        info.imageUsage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    }
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                            ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                            : caps.currentTransform;
    info.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                              ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                              : VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR;
    info.presentMode = mode;
    info.clipped = VK_TRUE;
    info.oldSwapchain = m_state->swapchain;
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    INK_VK_TRY(vkCreateSwapchainKHR(d.device, &info, nullptr, &swapchain));
    for (ImageId id : m_state->images) {
        d.remove_external_image(id);
    }
    m_state->images.clear();
    m_state->render_done.clear();
    if (m_state->swapchain != VK_NULL_HANDLE) {
        vkDestroySwapchainKHR(d.device, m_state->swapchain, nullptr);
    }
    m_state->swapchain = swapchain;
    m_state->format = chosen.format;
    m_state->mode = mode;

    INK_VK_TRY(vkGetSwapchainImagesKHR(d.device, swapchain, &count, nullptr));
    std::vector<VkImage> raw(count);
    INK_VK_TRY(vkGetSwapchainImagesKHR(d.device, swapchain, &count, raw.data()));
    for (std::uint32_t i = 0; i < count; ++i) {
        auto id =
            d.add_external_image(raw[i], chosen.format, extent, "swapchain " + std::to_string(i));
        if (!id) {
            return id.error();
        }
        m_state->images.push_back(*id);
        VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore s = VK_NULL_HANDLE;
        INK_VK_TRY(vkCreateSemaphore(d.device, &sem, nullptr, &s));
        m_state->render_done.emplace_back(d.device, s);
    }
    m_extent = extent;
    m_format = from_vk(chosen.format);
    ++m_generation;
    log::debug("gpu", "swapchain {}x{} {} images, {}", extent.width, extent.height, count,
               format_name(m_format));
    return {};
}

Result<std::optional<PresentTarget>> SwapchainPresenter::acquire() {
    DeviceImpl& d = m_device.impl();
    if (m_dirty || m_extent.width == 0) {
        INK_TRY(recreate());
        if (m_extent.width == 0) {
            return std::optional<PresentTarget>{};
        }
    }
    VkSemaphore acquired = m_state->acquired[m_device.frame_slot()].get();
    std::uint32_t index = 0;
    VkResult r = vkAcquireNextImageKHR(d.device, m_state->swapchain, UINT64_MAX, acquired,
                                       VK_NULL_HANDLE, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        INK_TRY(recreate());
        return std::optional<PresentTarget>{}; // skip this frame; the next one draws
    }
    if (r == VK_SUBOPTIMAL_KHR) {
        m_dirty = true; // the image is still usable; recreate after presenting it
    } else if (r != VK_SUCCESS) {
        return d.failed(r, "vkAcquireNextImageKHR");
    }
    m_state->image_index = index;
    m_state->holding_image = true;
    ImageId image = m_state->images[index];
    // Swapchain images come back with undefined contents.
    d.image(image).state = ImageState{};
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = acquired;
    wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    d.submit_waits.push_back(wait);
    return std::optional<PresentTarget>(PresentTarget{image, m_extent, m_format});
}

Result<void> SwapchainPresenter::present() {
    DeviceImpl& d = m_device.impl();
    INK_CHECK(m_state->holding_image, "present without a successful acquire");
    m_state->holding_image = false;
    const std::uint32_t index = m_state->image_index;
    ImageSlot& img = d.image(m_state->images[index]);
    CommandList* cmd = m_device.current_commands();
    INK_CHECK(cmd != nullptr, "present outside a frame");
    d.transition(static_cast<VkCommandBuffer>(d.frame().cmd), img,
                 {VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE});
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = m_state->render_done[index].get();
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    d.submit_signals.push_back(signal);
    INK_TRY(m_device.submit_frame());

    VkSemaphore wait = m_state->render_done[index].get();
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    info.pSwapchains = &m_state->swapchain;
    info.pImageIndices = &index;
    VkResult r = vkQueuePresentKHR(d.context->queue(), &info);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
        m_dirty = true;
        return {};
    }
    if (r != VK_SUCCESS) {
        return d.failed(r, "vkQueuePresentKHR");
    }
    return {};
}

Result<void> SwapchainPresenter::resize(Extent extent) {
    if (extent != m_extent) {
        m_dirty = true;
    }
    return {};
}

} // namespace ink::gpu
