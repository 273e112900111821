#include <ink/render/style_params.hpp>

#include <algorithm>

namespace ink::render {

std::uint32_t pipeline_shades(std::uint8_t key_shades) {
    if (key_shades == 0) {
        return DEFAULT_SHADES;
    }
    return std::min<std::uint32_t>(key_shades, MAX_SHADES);
}

std::uint32_t pipeline_bands(std::uint8_t key_bands) {
    if (key_bands == 0) {
        return DEFAULT_BANDS;
    }
    return std::min<std::uint32_t>(key_bands, scene::MAX_BANDS);
}

PipelineKey style_pipeline_key(const scene::Style& style) {
    PipelineKey key;
    key.model = static_cast<std::uint8_t>(style.model);
    switch (style.model) {
    case scene::ShadingModel::CelRgb:
    case scene::ShadingModel::CelHsl:
    case scene::ShadingModel::Combined:
        key.shades = static_cast<std::uint8_t>(pipeline_shades(style.shades));
        break;
    case scene::ShadingModel::CelBands:
        key.bands = static_cast<std::uint8_t>(pipeline_bands(style.bands));
        break;
    case scene::ShadingModel::Plain:
    case scene::ShadingModel::Hatch:
        break;
    }
    return key;
}

void write_style_params(const scene::Style& style, ObjectData& object) {
    object.style = {static_cast<float>(pipeline_shades(style.shades)), style.dark_floor,
                    static_cast<float>(pipeline_bands(style.bands)), style.hatch_scale};
    for (int i = 0; i < scene::MAX_BANDS; ++i) {
        const auto u = static_cast<std::size_t>(i);
        object.thresholds[i] = style.thresholds[u];
        object.band_colors[u] = glm::vec4(style.band_colors[u], 1.0f);
    }
}

} // namespace ink::render
