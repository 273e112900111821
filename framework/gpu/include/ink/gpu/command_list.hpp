#pragma once
// API-neutral command recording for one frame. Image layouts and barriers are tracked for the
// caller: a pass declares what it writes (attachments) and what it samples (reads).

#include <ink/gpu/types.hpp>

#include <array>
#include <cstdint>
#include <span>

namespace ink::gpu {

class Device;

/// What a pass does with an attachment's old contents.
enum class LoadOp : std::uint8_t { Clear, Load, DontCare };

/// One colour or depth attachment of a pass. An invalid image leaves a colour slot unused.
struct Attachment {
    ImageId image;
    LoadOp load = LoadOp::Clear;
    std::array<float, 4> clear_color{0.0f, 0.0f, 0.0f, 1.0f}; ///< float formats
    std::array<std::uint32_t, 4> clear_uint{0, 0, 0, 0};      ///< integer formats
    float clear_depth = 1.0f;
    bool store = true; ///< false: the contents are not needed after the pass
};

/// A render pass: attachments written and images sampled by its draws.
struct PassDesc {
    const char* name = "pass";
    std::array<Attachment, 4> colors{};
    std::uint32_t color_count = 0;
    Attachment depth{};             ///< unused when depth.image is invalid
    bool depth_read_only = false;   ///< depth tested but not written (and may also be sampled)
    std::span<const ImageId> reads; ///< images the pass samples
    Extent extent;                  ///< render area; 0 means the first attachment's size
};

/// One write into a descriptor set binding.
struct SetWrite {
    std::uint32_t binding = 0;
    BufferId buffer; ///< uniform or storage buffer
    std::uint64_t offset = 0;
    std::uint64_t range = 0; ///< 0: the whole buffer
    ImageId image;           ///< combined image sampler
    SamplerId sampler;

    /// A uniform or storage buffer binding (range 0: the whole buffer).
    static SetWrite of_buffer(std::uint32_t binding, BufferId buffer, std::uint64_t offset = 0,
                              std::uint64_t range = 0) {
        SetWrite w;
        w.binding = binding;
        w.buffer = buffer;
        w.offset = offset;
        w.range = range;
        return w;
    }
    /// A combined image sampler binding.
    static SetWrite of_image(std::uint32_t binding, ImageId image, SamplerId sampler) {
        SetWrite w;
        w.binding = binding;
        w.image = image;
        w.sampler = sampler;
        return w;
    }
};

/// Fixed descriptor set slots shared by every pipeline (one global pipeline layout).
enum SetSlot : std::uint32_t {
    SET_FRAME = 0,    ///< b0 frame uniform, b1 object storage buffer, b2-b3 global textures
    SET_MATERIAL = 1, ///< b0 base colour texture
    SET_PASS = 2,     ///< b0-b3 pass inputs (previous passes' targets)
    /// b0 one object's data: a uniform block at a per-draw dynamic offset (bind_set's
    /// `dynamic_offset`). On lavapipe a fragment shader reads a uniform block with a branch-free
    /// gather per lane, a storage buffer with a bounds-checked load per lane: several times
    /// dearer.
    SET_OBJECT = 3,
};

/// Number of descriptor set slots.
inline constexpr std::uint32_t SET_COUNT = 4;

/// Size of the push-constant block visible to both stages.
inline constexpr std::uint32_t PUSH_CONSTANT_BYTES = 128;

/// Counters per frame (HUD and capture).
struct CommandStats {
    std::uint32_t draws = 0;
    std::uint32_t pipeline_binds = 0;
    std::uint32_t descriptor_binds = 0;
    std::uint64_t triangles = 0;

    /// The counters recorded between two readings of CommandList::stats().
    friend CommandStats operator-(const CommandStats& after, const CommandStats& before) {
        return {after.draws - before.draws, after.pipeline_binds - before.pipeline_binds,
                after.descriptor_binds - before.descriptor_binds,
                after.triangles - before.triangles};
    }
};

/// Records one frame's commands. Obtained from Device::begin_frame(); valid until the frame
/// is submitted.
class CommandList {
  public:
    CommandList(const CommandList&) = delete;
    CommandList& operator=(const CommandList&) = delete;

    /// Starts a pass (dynamic rendering); transitions attachments and reads as needed.
    void begin_pass(const PassDesc& pass);
    /// Ends the current pass.
    void end_pass();

    /// Binds a pipeline (skipped when it is already bound).
    void bind_pipeline(PipelineId pipeline);
    /// Binds a persistent descriptor set at `slot`. `dynamic_offset` (bytes, a multiple of
    /// Device::uniform_offset_alignment()) places SET_OBJECT's uniform block; other slots have
    /// no dynamic binding and take 0.
    void bind_set(std::uint32_t slot, DescriptorSetId set, std::uint32_t dynamic_offset = 0);
    /// Allocates a set from this frame's pool, writes it and binds it at `slot`.
    void bind_transient_set(std::uint32_t slot, std::span<const SetWrite> writes);
    /// Pushes constants visible to the vertex and fragment stages.
    void push_constants(const void* data, std::uint32_t size, std::uint32_t offset = 0);
    void bind_vertex_buffer(BufferId buffer, std::uint64_t offset = 0);
    void bind_index_buffer(BufferId buffer, IndexType type, std::uint64_t offset = 0);
    void draw(std::uint32_t vertices, std::uint32_t instances = 1, std::uint32_t first_vertex = 0,
              std::uint32_t first_instance = 0);
    void draw_indexed(std::uint32_t indices, std::uint32_t instances = 1,
                      std::uint32_t first_index = 0, std::int32_t vertex_offset = 0,
                      std::uint32_t first_instance = 0);
    /// Restricts drawing to a rectangle of the current pass.
    void set_scissor(std::int32_t x, std::int32_t y, std::uint32_t width, std::uint32_t height);

    /// Writes a GPU timestamp; returns its query index in this frame (or UINT32_MAX when
    /// timestamps are unavailable or the frame's queries are used up).
    std::uint32_t write_timestamp();

    /// Copies mip 0, layer 0 of `image` into `buffer` (tightly packed rows) for readback.
    void copy_image_to_buffer(ImageId image, BufferId buffer);
    /// Makes an image ready for sampling outside a pass (e.g. a target read next frame).
    void prepare_for_sampling(ImageId image);

    /// Counters since the frame began.
    [[nodiscard]] const CommandStats& stats() const { return m_stats; }

  private:
    friend class Device;
    explicit CommandList(Device& device) : m_device(&device) {}
    void reset(void* command_buffer);

    Device* m_device;
    void* m_cmd = nullptr; // VkCommandBuffer, kept opaque so this header has no Vulkan
    PipelineId m_bound_pipeline;
    std::uint32_t m_timestamps = 0;
    bool m_in_pass = false;
    CommandStats m_stats;
};

} // namespace ink::gpu
