#pragma once
// The GPU device as the renderer sees it: resources by handle, pipelines from descriptions,
// frames in flight. No Vulkan types here; the implementation lives in framework/gpu/src.

#include <ink/core/result.hpp>
#include <ink/gpu/command_list.hpp>
#include <ink/gpu/pipeline_desc.hpp>
#include <ink/gpu/types.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ink::gpu {

class Context;
struct DeviceImpl;

/// How to create a Device.
struct DeviceOptions {
    bool validation = false; ///< Khronos validation layer + messenger (INK_VALIDATION=1 forces)
    std::string device;      ///< "", "cpu"/"lavapipe", "gpu" or a name substring (INK_DEVICE)
    /// On-disk VkPipelineCache; empty: $XDG_CACHE_HOME/inkwell (or ~/.cache/inkwell). "none"
    /// disables it.
    std::filesystem::path pipeline_cache;
    /// Test aid: the submit of frame `inject_device_lost_at` (a frame serial, 1 = the first)
    /// fails with VK_ERROR_DEVICE_LOST and the device stays lost; 0 never. The environment
    /// variable INK_INJECT_DEVICE_LOST=K sets it when this is 0 (docs/errors.md).
    std::uint64_t inject_device_lost_at = 0;
};

/// How long a frame's fence may take before the device counts as lost (a hung GPU).
inline constexpr double GPU_HANG_SECONDS = 30.0;

/// Facts about the chosen device, for logs and reports.
struct DeviceInfo {
    std::string name;
    std::string driver;
    std::string api_version;
    bool cpu = false;
    bool timestamps = false;
    double timestamp_period_ns = 1.0;
    std::uint32_t timestamp_valid_bits = 0;
};

/// Timestamps of a completed frame (read without stalling, two frames after it was recorded).
struct CompletedTimestamps {
    std::uint64_t serial = 0;         ///< frame serial the ticks belong to
    std::vector<std::uint64_t> ticks; ///< in write_timestamp() order; raw device ticks
};

/// GPU objects alive now (soak tests and leak checks: flat over a long run).
struct LiveObjects {
    std::uint32_t memory_allocations = 0; ///< VkDeviceMemory objects (allocator blocks)
    std::uint64_t memory_bytes = 0;       ///< bytes in those allocations
    std::uint32_t buffers = 0;
    std::uint32_t images = 0;
    /// Descriptor sets allocated: persistent ones (alive or awaiting deferred release) plus the
    /// transient sets each frame slot holds until its pool is reset.
    std::uint32_t descriptor_sets = 0;
    std::uint32_t retired = 0; ///< objects awaiting deferred destruction
};

/// Frames recorded at once on the CPU while the GPU works on earlier ones.
inline constexpr std::uint32_t FRAMES_IN_FLIGHT = 2;

/// Resource-owning GPU device. Destroy() of a resource is deferred until the GPU is done.
class Device {
  public:
    /// Headless device (no surface).
    static Result<std::unique_ptr<Device>> create(const DeviceOptions& options);
    /// Device presenting to a GLFW window (`glfw_window` is a GLFWwindow*).
    static Result<std::unique_ptr<Device>> create_windowed(void* glfw_window,
                                                           const DeviceOptions& options);
    /// Device created over an existing context (windowed: the context carries the surface).
    static Result<std::unique_ptr<Device>> create(std::unique_ptr<Context> context,
                                                  const DeviceOptions& options);
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;
    ~Device();

    [[nodiscard]] DeviceInfo info() const;
    /// minUniformBufferOffsetAlignment: what a SET_OBJECT dynamic offset is a multiple of.
    [[nodiscard]] std::uint32_t uniform_offset_alignment() const;
    /// Validation warnings + errors seen so far (0 when validation is off).
    [[nodiscard]] std::uint32_t validation_messages() const;
    [[nodiscard]] bool validation_enabled() const;
    /// Whether the device was lost: every later frame fails with ErrorKind::DeviceLost.
    [[nodiscard]] bool lost() const;
    /// Counts of live GPU objects (cheap; no Vulkan calls).
    [[nodiscard]] LiveObjects live_objects() const;

    // Resources ------------------------------------------------------------------------------
    Result<BufferId> create_buffer(const BufferDesc& desc);
    /// Writes bytes at `offset`: directly when host-visible, else through a staging copy that
    /// runs at the next flush_uploads() (or the next frame).
    Result<void> write_buffer(BufferId buffer, std::span<const std::byte> bytes,
                              std::uint64_t offset = 0);
    /// Host pointer of an Upload/Readback buffer (nullptr for GpuOnly).
    void* mapped(BufferId buffer);
    /// Makes GPU writes to a Readback buffer visible to the host (call after the frame is done).
    void invalidate(BufferId buffer);
    [[nodiscard]] std::uint64_t buffer_size(BufferId buffer) const;

    Result<ImageId> create_image(const ImageDesc& desc);
    /// Uploads one mip level of one layer (tightly packed texels); when `generate_mips` the
    /// rest of the chain is filtered down from it.
    Result<void> write_image(ImageId image, std::span<const std::byte> texels,
                             std::uint32_t layer = 0, std::uint32_t mip = 0,
                             bool generate_mips = false);
    [[nodiscard]] Extent image_extent(ImageId image) const;
    [[nodiscard]] Format image_format(ImageId image) const;

    Result<SamplerId> create_sampler(const SamplerDesc& desc);

    /// A pipeline for the description, created once per distinct description (hash).
    Result<PipelineId> create_pipeline(const PipelineDesc& desc);
    /// VkPipelines created so far (tests assert nothing is compiled mid-run).
    [[nodiscard]] std::uint64_t pipelines_created() const;

    /// A persistent descriptor set for a SetSlot, written once (e.g. per material).
    Result<DescriptorSetId> create_set(std::uint32_t slot, std::span<const SetWrite> writes);

    void destroy(BufferId buffer);
    void destroy(ImageId image);
    void destroy(DescriptorSetId set);

    /// Submits pending staging uploads and waits for them (load time only).
    Result<void> flush_uploads();

    // Frames ---------------------------------------------------------------------------------
    /// Waits for the frame slot's previous use (frame N-2) to finish, releases what it held,
    /// collects its timestamps and begins recording.
    Result<CommandList*> begin_frame();
    /// Submits the frame (no presentation; presenters add their own semaphores).
    Result<void> submit_frame();
    /// Ends recording without submitting (nothing to draw, e.g. a minimised window).
    void abandon_frame();
    /// Serial of the frame being recorded (or last recorded).
    [[nodiscard]] std::uint64_t frame_serial() const;
    /// Frame-in-flight slot of the current frame (0 .. FRAMES_IN_FLIGHT-1).
    [[nodiscard]] std::uint32_t frame_slot() const;
    /// Timestamps of the newest frame that completed since the last call, if any.
    std::optional<CompletedTimestamps> take_completed_timestamps();
    /// Blocks until the GPU is idle (setup, resize, readback for screenshots, teardown). On a
    /// lost device it returns at once (lost() says so).
    void wait_idle();
    /// Whether the frame with this serial is known to have completed on the GPU.
    [[nodiscard]] bool frame_completed(std::uint64_t serial) const;
    /// The command list of the frame being recorded (nullptr outside a frame).
    [[nodiscard]] CommandList* current_commands();

    /// Backend access for presenters and tests (framework/gpu only).
    [[nodiscard]] DeviceImpl& impl() { return *m_impl; }
    [[nodiscard]] Context& context();

  private:
    Device();
    std::unique_ptr<DeviceImpl> m_impl;
    friend class CommandList;
};

} // namespace ink::gpu
