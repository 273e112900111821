#pragma once
// The frame as data: what render_prepare hands the renderer. The renderer reads this list,
// never the live registry.

#include <ink/core/handle.hpp>
#include <ink/gpu/types.hpp>
#include <ink/render/gpu_types.hpp>
#include <ink/render/pipeline_key.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace ink::render {

/// One draw: a mesh with a material through the pipeline its key selects.
struct DrawItem {
    PipelineKey key;
    gpu::PipelineId pipeline; ///< resolved from the key in render_prepare; recording only binds
    MeshHandle mesh;
    MaterialHandle material;
    std::uint32_t object = 0;   ///< index into DrawList::objects (the shader's firstInstance)
    float depth = 0.0f;         ///< view-space distance of the object's centre (for sorting)
    std::uint64_t sort_key = 0; ///< filled by DrawList::sort()
};

/// Draws of one frame and their per-object data.
struct DrawList {
    std::vector<ObjectData> objects;
    std::vector<DrawItem> items;

    void clear() {
        objects.clear();
        items.clear();
    }
    /// Adds per-object data; returns its index for DrawItem::object.
    std::uint32_t add_object(const ObjectData& data) {
        objects.push_back(data);
        return static_cast<std::uint32_t>(objects.size() - 1);
    }
    /// Orders opaque draws by pipeline key (one bind per distinct key), then front to back (so
    /// early depth testing skips hidden fragments: overdraw is what costs most on a CPU
    /// rasteriser), then material, then mesh; blended draws go last, back to front. Stable.
    void sort();
};

/// Camera matrices for a frame (Vulkan clip space: y down, depth 0..1).
struct RenderView {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f};
    glm::vec3 position{0.0f};
};

} // namespace ink::render
