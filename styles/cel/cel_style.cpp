#include "cel/cel_style.hpp"

#include "common/color_math.hpp"

#include <ink/core/check.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace ink::styles {

Result<void> parse_cel_params(JsonReader& in, CelParams& p) {
    INK_TRY(in.read("shades", p.shades, 1, MAX_SHADES));
    INK_TRY(in.read("dark_floor", p.dark_floor, Range{0.0, 1.0}));
    auto has_bands = in.read("bands", p.bands, 1, MAX_BANDS);
    if (!has_bands) {
        return has_bands.error();
    }
    // The defaults describe three bands; any other count must say what it wants.
    const bool custom = *has_bands && p.bands != DEFAULT_BANDS;
    auto thresholds = in.array("thresholds", p.bands - 1, p.bands - 1);
    if (!thresholds) {
        return in.fail("thresholds",
                       fmt::format("must be an array of bands - 1 = {} increasing numbers in "
                                   "(0, 1) (the boundaries between bands), got {}",
                                   p.bands - 1, quote_json(*in.find("thresholds"))));
    }
    if (*thresholds) {
        std::array<float, MAX_BANDS> t{1.0f, 1.0f, 1.0f, 1.0f};
        for (std::size_t i = 0; i + 1 < p.bands; ++i) {
            auto v = in.element_number("thresholds", i, Range{0.0, 1.0, true, true});
            if (!v) {
                return v.error();
            }
            if (i > 0 && *v <= t[i - 1]) {
                return in.fail(
                    "thresholds/" + std::to_string(i),
                    fmt::format("must be greater than thresholds[{}] ({})", i - 1, t[i - 1]));
            }
            t[i] = static_cast<float>(*v);
        }
        p.thresholds = t;
    } else if (custom && p.bands > 1) {
        return in.fail("thresholds", fmt::format("required when bands is {} (the defaults are "
                                                 "for {} bands)",
                                                 p.bands, DEFAULT_BANDS));
    }
    auto colors = in.array("band_colors", p.bands, p.bands);
    if (!colors) {
        return in.fail("band_colors",
                       fmt::format("must be an array of bands = {} colours [r, g, b], got {}",
                                   p.bands, quote_json(*in.find("band_colors"))));
    }
    if (*colors) {
        std::array<glm::vec3, MAX_BANDS> c{glm::vec3(1.0f), glm::vec3(1.0f), glm::vec3(1.0f),
                                           glm::vec3(1.0f)};
        for (std::size_t i = 0; i < p.bands; ++i) {
            auto v = in.element_vec3("band_colors", i, Range{0.0, 1.0});
            if (!v) {
                return v.error();
            }
            c[i] = *v;
        }
        p.band_colors = c;
    } else if (custom) {
        return in.fail("band_colors", fmt::format("required when bands is {} (the defaults are "
                                                  "for {} bands)",
                                                  p.bands, DEFAULT_BANDS));
    }
    return {};
}

namespace {

// The thresholds as linear luminance (color::srgb_encode_fit_inverse, a bisection). Style data
// is written for every object every frame and most objects share their thresholds, so the last
// conversion is kept.
glm::vec4 linear_thresholds(const std::array<float, MAX_BANDS>& thresholds) {
    thread_local std::array<float, MAX_BANDS> last{-1.0f, -1.0f, -1.0f, -1.0f};
    thread_local glm::vec4 linear{0.0f};
    if (thresholds != last) {
        for (std::size_t i = 0; i < MAX_BANDS; ++i) {
            linear[static_cast<glm::length_t>(i)] = color::srgb_encode_fit_inverse(thresholds[i]);
        }
        last = thresholds;
    }
    return linear;
}

} // namespace

void write_cel_params(const CelParams& p, render::StyleData& out, std::size_t first) {
    INK_CHECK(first + 6 < out.size(), "write_cel_params: the cel data runs past the style data");
    out[first] = {static_cast<float>(p.shades), p.dark_floor, static_cast<float>(p.bands), 0.0f};
    out[first + 1] = {p.thresholds[0], p.thresholds[1], p.thresholds[2], p.thresholds[3]};
    for (std::size_t i = 0; i < MAX_BANDS; ++i) {
        out[first + 2 + i] = glm::vec4(p.band_colors[i], 1.0f);
    }
    // cel.glsl compares the light's linear luminance with these, as the encoded intensity with
    // the thresholds (the shaders' encode rises): no encode per pixel.
    out[first + 6] = linear_thresholds(p.thresholds);
}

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

Result<void> CelStyle::parse(JsonReader& in, render::StyleParams& out) const {
    return parse_cel_params(in, out.get<CelParams>());
}

std::uint32_t CelStyle::bits_of(const CelParams& p) const {
    // Parsed values are in range; values set in code are kept there too.
    return m_mode == CelMode::Bands ? std::clamp<std::uint32_t>(p.bands, 1, MAX_BANDS)
                                    : std::clamp<std::uint32_t>(p.shades, 1, MAX_SHADES);
}

std::uint32_t CelStyle::key_bits(const ecs::World& world, ecs::Entity e) const {
    const CelParams* p = world.try_get<CelParams>(e);
    return bits_of(p != nullptr ? *p : CelParams{});
}

std::uint32_t CelStyle::default_bits() const {
    return bits_of(CelParams{});
}

void CelStyle::write_object(const ecs::World& world, ecs::Entity e, render::StyleData& out) const {
    const CelParams* p = world.try_get<CelParams>(e);
    const CelParams& params = p != nullptr ? *p : CelParams{};
    write_cel_params(params, out);
    if (m_mode == CelMode::Bands) {
        // cel-bands reads no shades or dark floor: style[0].xy (the push constants' copy) hold
        // its first two thresholds instead, decoded (style[6]), all it needs up to three bands.
        out[0].x = out[6].x;
        out[0].y = out[6].y;
    }
}

gpu::PipelineDesc CelStyle::specialize(const render::PipelineKey& key,
                                       const render::SceneTargets& targets) const {
    // The cel models read style[0].y of v_draw (cel-rgb and cel-hsl their dark floor, cel-bands
    // its second threshold), which opaque draws pass in the base colour's alpha instead;
    // cel-bands then reads its first threshold from the object's block (cel.glsl).
    const bool in_alpha = render::style_fits_alpha(key);
    const std::uint8_t varyings =
        render::surface_varyings(key, in_alpha ? 0 : render::VARYING_DRAW);
    gpu::PipelineDesc d = render::scene_pipeline_base(key, targets, varyings);
    d.name = std::string(name());
    d.fragment_shader = render::surface_shader("cel.frag", varyings);
    d.spec_constants.push_back({CEL_CONSTANT_MODE, static_cast<std::uint32_t>(m_mode)});
    if (in_alpha) {
        d.spec_constants.push_back({render::SPEC_STYLE_IN_ALPHA, 1u});
    }
    if (m_mode == CelMode::Bands) {
        // cel-bands reads the base colour only encoded (the band colour multiplies it).
        render::encode_base_per_vertex(key, d);
        d.spec_constants.push_back(
            {CEL_CONSTANT_BANDS, std::clamp<std::uint32_t>(key.style_bits, 1, MAX_BANDS)});
    } else {
        d.spec_constants.push_back(
            {CEL_CONSTANT_SHADES, std::clamp<std::uint32_t>(key.style_bits, 1, MAX_SHADES)});
    }
    return d;
}

} // namespace ink::styles
