#pragma once
// How a scene::Style reaches the GPU: the PipelineKey fields that select its pipeline variant
// and the ObjectData fields its shaders read. One place, next to the shaders that read them.

#include <ink/render/gpu_types.hpp>
#include <ink/render/pipeline_key.hpp>
#include <ink/scene/components.hpp>

#include <cstdint>

namespace ink::render {

using scene::DEFAULT_BANDS;
using scene::DEFAULT_SHADES;
using scene::MAX_SHADES;

/// The n_s specialisation value for a key's shades: 0 gives DEFAULT_SHADES, larger values are
/// clamped to MAX_SHADES.
std::uint32_t pipeline_shades(std::uint8_t key_shades);
/// The band-count specialisation value for a key's bands: 0 gives DEFAULT_BANDS, larger values
/// are clamped to scene::MAX_BANDS.
std::uint32_t pipeline_bands(std::uint8_t key_bands);

/// The key fields a Style selects: model, plus shades (cel-rgb, cel-hsl, combined) or bands
/// (cel-bands); fields the model ignores stay 0 so equal pipelines get equal keys. Pass, flags
/// and targets are the caller's to set.
PipelineKey style_pipeline_key(const scene::Style& style);

/// Writes ObjectData.style (shades, dark floor, bands, hatch scale), .thresholds and
/// .band_colors from a Style; other fields are left alone.
void write_style_params(const scene::Style& style, ObjectData& object);

} // namespace ink::render
