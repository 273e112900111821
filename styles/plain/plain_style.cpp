#include "plain/plain_style.hpp"

namespace ink::styles {

gpu::PipelineDesc PlainStyle::specialize(const render::PipelineKey& key,
                                         const render::SceneTargets& targets) const {
    gpu::PipelineDesc d = render::scene_pipeline_base(key, targets);
    d.name = "plain";
    d.fragment_shader = "plain.frag.spv";
    return d;
}

} // namespace ink::styles
