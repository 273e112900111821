#include "cel/cel_style.hpp"

#include <ink/render/style_params.hpp>

#include <algorithm>

namespace ink::styles {

std::string_view CelStyle::name() const {
    switch (m_mode) {
    case CelMode::Rgb:
        return "cel-rgb";
    case CelMode::Hsl:
        return "cel-hsl";
    case CelMode::Bands:
        break;
    }
    return "cel-bands";
}

gpu::PipelineDesc CelStyle::specialize(const render::PipelineKey& key,
                                       const render::SceneTargets& targets) const {
    gpu::PipelineDesc d = render::scene_pipeline_base(key, targets);
    d.name = std::string(name());
    d.fragment_shader = "cel.frag.spv";
    d.spec_constants.push_back({CEL_CONSTANT_MODE, static_cast<std::uint32_t>(m_mode)});
    if (m_mode == CelMode::Bands) {
        d.spec_constants.push_back({CEL_CONSTANT_BANDS, render::pipeline_bands(key.bands)});
    } else {
        d.spec_constants.push_back({CEL_CONSTANT_SHADES, render::pipeline_shades(key.shades)});
    }
    return d;
}

} // namespace ink::styles
