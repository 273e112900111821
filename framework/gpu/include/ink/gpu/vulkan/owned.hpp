#pragma once
// Move-only RAII ownership of device-level Vulkan objects: Owned<VkPipeline, vkDestroyPipeline>.

#include <ink/gpu/vulkan/vk.hpp>

#include <utility>

namespace ink::gpu {

/// Owns one Vulkan object created from a VkDevice; destroys it when reset or destroyed.
template <class T, auto DestroyFn>
class Owned {
  public:
    Owned() = default;
    Owned(VkDevice device, T handle) : m_device(device), m_handle(handle) {}
    Owned(const Owned&) = delete;
    Owned& operator=(const Owned&) = delete;
    Owned(Owned&& other) noexcept
        : m_device(other.m_device), m_handle(std::exchange(other.m_handle, VK_NULL_HANDLE)) {}
    Owned& operator=(Owned&& other) noexcept {
        if (this != &other) {
            reset();
            m_device = other.m_device;
            m_handle = std::exchange(other.m_handle, VK_NULL_HANDLE);
        }
        return *this;
    }
    ~Owned() { reset(); }

    /// The raw handle (still owned).
    [[nodiscard]] T get() const { return m_handle; }
    /// Gives up ownership without destroying.
    [[nodiscard]] T release() { return std::exchange(m_handle, VK_NULL_HANDLE); }
    explicit operator bool() const { return m_handle != VK_NULL_HANDLE; }

    /// Destroys the object now.
    void reset() {
        if (m_handle != VK_NULL_HANDLE) {
            DestroyFn(m_device, m_handle, nullptr);
            m_handle = VK_NULL_HANDLE;
        }
    }

  private:
    VkDevice m_device = VK_NULL_HANDLE;
    T m_handle = VK_NULL_HANDLE;
};

using OwnedShaderModule = Owned<VkShaderModule, vkDestroyShaderModule>;
using OwnedPipeline = Owned<VkPipeline, vkDestroyPipeline>;
using OwnedPipelineLayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using OwnedPipelineCache = Owned<VkPipelineCache, vkDestroyPipelineCache>;
using OwnedDescriptorSetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using OwnedDescriptorPool = Owned<VkDescriptorPool, vkDestroyDescriptorPool>;
using OwnedSampler = Owned<VkSampler, vkDestroySampler>;
using OwnedImageView = Owned<VkImageView, vkDestroyImageView>;
using OwnedFence = Owned<VkFence, vkDestroyFence>;
using OwnedSemaphore = Owned<VkSemaphore, vkDestroySemaphore>;
using OwnedCommandPool = Owned<VkCommandPool, vkDestroyCommandPool>;
using OwnedQueryPool = Owned<VkQueryPool, vkDestroyQueryPool>;
using OwnedBuffer = Owned<VkBuffer, vkDestroyBuffer>;
using OwnedImage = Owned<VkImage, vkDestroyImage>;
using OwnedMemory = Owned<VkDeviceMemory, vkFreeMemory>;

} // namespace ink::gpu
