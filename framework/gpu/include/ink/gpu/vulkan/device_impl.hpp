#pragma once
// Backend-internal state behind ink::gpu::Device: resource pools, frames in flight, deferred
// destruction, descriptor layouts, pipeline cache. Only framework/gpu and its tests use it.

#include <ink/gpu/device.hpp>
#include <ink/gpu/retire_list.hpp>
#include <ink/gpu/vulkan/context.hpp>
#include <ink/gpu/vulkan/memory.hpp>
#include <ink/gpu/vulkan/owned.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

namespace ink::gpu {

/// Vulkan format of a neutral Format.
VkFormat to_vk(Format format);
/// Neutral format of a VkFormat (Undefined when unknown).
Format from_vk(VkFormat format);

/// A slot array with generations: handles to released slots are detected.
template <class T, class Tag>
class Pool {
  public:
    Handle<Tag> add(T value) {
        std::uint32_t index;
        if (!m_free.empty()) {
            index = m_free.back();
            m_free.pop_back();
            m_slots[index].value = std::move(value);
            m_slots[index].alive = true;
        } else {
            index = static_cast<std::uint32_t>(m_slots.size());
            m_slots.push_back({std::move(value), 1, true});
        }
        return Handle<Tag>{index, m_slots[index].generation};
    }
    T* get(Handle<Tag> h) {
        if (h.index >= m_slots.size() || !m_slots[h.index].alive ||
            m_slots[h.index].generation != h.generation) {
            return nullptr;
        }
        return &m_slots[h.index].value;
    }
    const T* get(Handle<Tag> h) const { return const_cast<Pool*>(this)->get(h); }
    /// Moves the value out and frees the slot (the generation is bumped).
    std::optional<T> take(Handle<Tag> h) {
        T* v = get(h);
        if (v == nullptr) {
            return std::nullopt;
        }
        std::optional<T> out(std::move(*v));
        Slot& s = m_slots[h.index];
        s.value = T{};
        s.alive = false;
        ++s.generation;
        m_free.push_back(h.index);
        return out;
    }
    /// Slots holding a value.
    [[nodiscard]] std::size_t live() const { return m_slots.size() - m_free.size(); }
    template <class F>
    void for_each(F&& f) {
        for (Slot& s : m_slots) {
            if (s.alive) {
                f(s.value);
            }
        }
    }

  private:
    struct Slot {
        T value;
        std::uint32_t generation = 1;
        bool alive = false;
    };
    std::vector<Slot> m_slots;
    std::vector<std::uint32_t> m_free;
};

/// Synchronisation state of an image (whole image: every mip and layer share it).
struct ImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

struct BufferSlot {
    VkBuffer buffer = VK_NULL_HANDLE;
    Allocation memory;
    BufferDesc desc;
};

struct ImageSlot {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    Allocation memory; ///< invalid for swapchain images (not ours)
    ImageDesc desc;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    ImageState state;
    bool external = false; ///< swapchain image: we own only the view
};

struct PipelineSlot {
    VkPipeline pipeline = VK_NULL_HANDLE;
    std::uint64_t hash = 0;
};

/// Per frame-in-flight resources.
struct FrameSlot {
    OwnedCommandPool pool;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    OwnedFence fence;
    OwnedDescriptorPool descriptors;
    OwnedQueryPool queries;
    std::uint64_t serial = 0;         ///< serial of the frame last submitted in this slot
    std::uint32_t timestamps = 0;     ///< timestamps written by that frame
    std::uint32_t transient_sets = 0; ///< sets allocated from `descriptors` since its reset
    bool submitted = false;
};

/// Timestamp queries per frame.
inline constexpr std::uint32_t MAX_TIMESTAMPS = 64;

/// Size of the zeroed buffer behind unwritten uniform bindings.
inline constexpr std::uint64_t DUMMY_UNIFORM_BYTES = 512;

struct DeviceImpl {
    std::unique_ptr<Context> context;
    std::unique_ptr<DeviceAllocator> allocator;
    VkDevice device = VK_NULL_HANDLE;

    Pool<BufferSlot, BufferTag> buffers;
    Pool<ImageSlot, ImageTag> images;
    Pool<OwnedSampler, SamplerTag> samplers;
    Pool<PipelineSlot, PipelineTag> pipelines;
    Pool<VkDescriptorSet, DescriptorSetTag> sets;
    std::unordered_map<std::uint64_t, PipelineId> pipeline_by_hash;
    std::vector<std::pair<SamplerDesc, SamplerId>> sampler_cache;
    std::uint64_t pipelines_created = 0;

    // One global layout keeps every descriptor set compatible with every pipeline.
    std::array<OwnedDescriptorSetLayout, SET_COUNT> set_layouts;
    OwnedPipelineLayout pipeline_layout;
    OwnedDescriptorPool persistent_pool;
    OwnedPipelineCache pipeline_cache;
    std::filesystem::path pipeline_cache_path;
    std::unordered_map<std::string, OwnedShaderModule> shader_modules;

    std::array<FrameSlot, FRAMES_IN_FLIGHT> frames;
    FrameSerials serials;
    std::uint32_t current_slot = 0;
    bool recording = false;
    std::unique_ptr<CommandList> command_list;
    std::optional<CompletedTimestamps> completed_timestamps;

    // Every binding of every set is always written and all SET_COUNT sets are always bound:
    // lavapipe reads every descriptor of the layout at draw time, so unwritten bindings crash
    // it. Missing bindings get these stand-ins (white 1x1 texture, zeroed buffers).
    BufferId dummy_uniform; // DUMMY_UNIFORM_BYTES
    BufferId dummy_storage;
    ImageId dummy_image;
    SamplerId dummy_sampler;
    std::array<VkDescriptorSet, SET_COUNT> default_sets{};

    // Deferred destruction, typed lists (Granite style).
    RetireList<BufferSlot> retired_buffers;
    RetireList<ImageSlot> retired_images;
    RetireList<VkDescriptorSet> retired_sets;

    // Load-time uploads.
    OwnedCommandPool upload_pool;
    VkCommandBuffer upload_cmd = VK_NULL_HANDLE;
    OwnedFence upload_fence;
    std::vector<BufferSlot> upload_staging;
    std::vector<ImageId> upload_images; ///< images to make sampleable when uploads finish

    // Semaphores the next submit waits on / signals (set by presenters).
    std::vector<VkSemaphoreSubmitInfo> submit_waits;
    std::vector<VkSemaphoreSubmitInfo> submit_signals;

    // Device loss: once lost, no frame begins or submits again (docs/errors.md).
    bool lost = false;
    std::uint64_t inject_lost_at = 0; ///< frame serial whose submit fails (0: never)

    FrameSlot& frame() { return frames[current_slot]; }
    /// The error for a failed call; VK_ERROR_DEVICE_LOST also marks the device lost.
    Error failed(VkResult result, std::string_view what);
    /// Waits for a fence in slices, so a hung GPU becomes a device loss after GPU_HANG_SECONDS
    /// instead of a wait forever.
    Result<void> wait_fence(VkFence fence, std::string_view what);
    BufferSlot& buffer(BufferId id);
    ImageSlot& image(ImageId id);

    /// Records a barrier moving `img` to the new state (no-op when nothing changes).
    void transition(VkCommandBuffer cmd, ImageSlot& img, const ImageState& to) const;
    /// Registers an image owned elsewhere (swapchain) with a view of our own.
    Result<ImageId> add_external_image(VkImage image, VkFormat format, Extent extent,
                                       const std::string& name);
    /// Releases an external image's view (after wait_idle).
    void remove_external_image(ImageId id);
    /// Begins the load-time upload command buffer if needed.
    Result<VkCommandBuffer> upload_commands();
    void destroy_now(BufferSlot& slot);
    void destroy_now(ImageSlot& slot);
    void collect(std::uint64_t completed);
    Result<void> create_layouts();
    Result<void> create_frames();
    Result<void> create_defaults(Device& device);
    void load_pipeline_cache();
    void save_pipeline_cache() const;
    Result<VkShaderModule> shader_module(const std::string& name);
};

/// Writes descriptors into a set allocated for SetSlot `slot`.
void write_set(DeviceImpl& d, VkDescriptorSet set, std::uint32_t slot,
               std::span<const SetWrite> writes);

} // namespace ink::gpu
