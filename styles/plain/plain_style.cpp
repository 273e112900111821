#include "plain/plain_style.hpp"

namespace ink::styles {

gpu::PipelineDesc PlainStyle::specialize(const render::PipelineKey& key,
                                         const render::SceneTargets& targets) const {
    // plain reads nothing of its own: the varyings are the key's (styles/CMakeLists.txt builds
    // plain.frag for every set).
    const std::uint8_t varyings = render::surface_varyings(key, 0);
    gpu::PipelineDesc d = render::scene_pipeline_base(key, targets, varyings);
    d.name = "plain";
    d.fragment_shader = render::surface_shader("plain.frag", varyings);
    return d;
}

} // namespace ink::styles
