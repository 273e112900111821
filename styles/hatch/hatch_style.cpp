#include "hatch/hatch_style.hpp"

#include "cel/cel_style.hpp"
#include "common/tam_math.hpp"

#include <ink/core/log.hpp>
#include <ink/render/renderer.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>

namespace ink::styles {
namespace {

constexpr std::array<std::string_view, 3> BLENDS = {"two-tone", "table1", "six-way"};
constexpr std::array<std::string_view, 3> COORDS = {"uv", "object", "screen"};
constexpr std::array<std::string_view, 3> CEL_MODELS = {"rgb", "hsl", "bands"};
constexpr std::array<std::string_view, 2> ORDERS = {"cel-then-hatch", "hatch-then-cel"};

static_assert(static_cast<int>(CelModel::Rgb) == static_cast<int>(CelMode::Rgb) &&
              static_cast<int>(CelModel::Hsl) == static_cast<int>(CelMode::Hsl) &&
              static_cast<int>(CelModel::Bands) == static_cast<int>(CelMode::Bands));

// The folder relative "tam" folders are read from: that of the file naming them.
std::filesystem::path folder_of(const std::string& file) {
    std::error_code ec;
    const std::filesystem::path p(file);
    return std::filesystem::is_regular_file(p, ec) ? p.parent_path() : std::filesystem::path();
}

template <class Enum, std::size_t N>
Result<void> read_enum(JsonReader& in, std::string_view key,
                       const std::array<std::string_view, N>& names, Enum& out) {
    std::size_t index = 0;
    auto got = in.read_choice(key, names, index);
    if (!got) {
        return got.error();
    }
    if (*got) {
        out = static_cast<Enum>(index);
    }
    return {};
}

} // namespace

std::uint32_t HatchKey::pack() const {
    return static_cast<std::uint32_t>(blend) | static_cast<std::uint32_t>(coords) << 2 |
           static_cast<std::uint32_t>(cel) << 4 | static_cast<std::uint32_t>(order) << 6 |
           (levels & 31u) << 8;
}

HatchKey HatchKey::unpack(std::uint32_t bits) {
    HatchKey k;
    k.blend = static_cast<HatchBlend>(std::min(bits & 3u, 2u));
    k.coords = static_cast<HatchCoords>(std::min((bits >> 2) & 3u, 2u));
    k.cel = static_cast<CelModel>(std::min((bits >> 4) & 3u, 2u));
    k.order = static_cast<CombineOrder>((bits >> 6) & 1u);
    k.levels = (bits >> 8) & 31u;
    return k;
}

Result<void> parse_hatch_params(JsonReader& in, HatchParams& p, TamSet& tams) {
    if (in.has("tam")) {
        std::string spec;
        auto got = in.read("tam", spec);
        if (!got) {
            return in.fail("tam", "must be a TAM name (hatch, crosshatch, stipple, splotch) or a "
                                  "TAM folder, got " +
                                      quote_json(*in.find("tam")));
        }
        auto index = tams.add(spec, folder_of(in.file()));
        if (!index) {
            return in.fail("tam", index.error().message);
        }
        p.tam = *index;
    }
    INK_TRY(in.read("hatch_scale", p.hatch_scale, Range{0.0, MAX_HATCH_SCALE, true, false}));
    INK_TRY(read_enum(in, "blend", BLENDS, p.blend));
    INK_TRY(read_enum(in, "coords", COORDS, p.coords));
    if (p.blend != HatchBlend::TwoTone && tams.tones(p.tam) != tam_math::FIXED_TONES) {
        const std::string_view key = in.has("blend") ? "blend" : "tam";
        return in.fail(key, fmt::format("{} needs a TAM of {} tones; \"{}\" has {} (use "
                                        "two-tone)",
                                        BLENDS[static_cast<std::size_t>(p.blend)],
                                        tam_math::FIXED_TONES, tams.key(p.tam), tams.tones(p.tam)));
    }
    return {};
}

std::string_view HatchStyle::name() const {
    return m_combined ? "combined" : "hatch";
}

Result<void> HatchStyle::parse(JsonReader& in, render::StyleParams& out) const {
    INK_TRY(parse_hatch_params(in, out.get<HatchParams>(), *m_tams));
    if (!m_combined) {
        return {};
    }
    CombinedParams& c = out.get<CombinedParams>();
    INK_TRY(read_enum(in, "cel", CEL_MODELS, c.cel));
    INK_TRY(read_enum(in, "order", ORDERS, c.order));
    return parse_cel_params(in, out.get<CelParams>());
}

HatchKey HatchStyle::key_of(const HatchParams& hatch, const CombinedParams& combined,
                            const CelParams& cel) const {
    HatchKey k;
    k.blend = hatch.blend;
    // Parsed parameters never pair table1 or six-way with another tone count; code might.
    if (m_tams->tones(hatch.tam) != tam_math::FIXED_TONES) {
        k.blend = HatchBlend::TwoTone;
    }
    k.coords = hatch.coords;
    if (m_combined) {
        k.cel = combined.cel;
        k.order = combined.order;
        k.levels = combined.cel == CelModel::Bands
                       ? std::clamp<std::uint32_t>(cel.bands, 1, MAX_BANDS)
                       : std::clamp<std::uint32_t>(cel.shades, 1, MAX_SHADES);
    }
    return k;
}

std::uint32_t HatchStyle::key_bits(const ecs::World& world, ecs::Entity e) const {
    const auto* h = world.try_get<HatchParams>(e);
    const auto* c = world.try_get<CombinedParams>(e);
    const auto* cel = world.try_get<CelParams>(e);
    return key_of(h != nullptr ? *h : HatchParams{}, c != nullptr ? *c : CombinedParams{},
                  cel != nullptr ? *cel : CelParams{})
        .pack();
}

std::uint32_t HatchStyle::default_bits() const {
    return key_of(HatchParams{}, CombinedParams{}, CelParams{}).pack();
}

void HatchStyle::write_object(const ecs::World& world, ecs::Entity e,
                              render::StyleData& out) const {
    const auto* h = world.try_get<HatchParams>(e);
    const HatchParams p = h != nullptr ? *h : HatchParams{};
    std::uint16_t tam = p.tam;
    if (!m_tams->uploaded(tam)) {
        // Registered after the last App::prepare(): not in the GPU array yet.
        if (!m_warned && tam != TamSet::DEFAULT) {
            log::warn("styles",
                      "TAM {} was added after load; drawing with the default TAM until "
                      "the scene is prepared again",
                      tam < m_tams->size() ? m_tams->key(tam) : std::to_string(tam));
            m_warned = true;
        }
        tam = TamSet::DEFAULT;
    }
    out[0] = {std::clamp(p.hatch_scale, 1e-3f, static_cast<float>(MAX_HATCH_SCALE)),
              static_cast<float>(m_tams->first_layer(tam)),
              static_cast<float>(m_tams->tones(tam) + 1), 0.0f};
    if (m_combined) {
        const auto* cel = world.try_get<CelParams>(e);
        write_cel_params(cel != nullptr ? *cel : CelParams{}, out, 1);
    }
}

gpu::PipelineDesc HatchStyle::specialize(const render::PipelineKey& key,
                                         const render::SceneTargets& targets) const {
    const HatchKey k = HatchKey::unpack(key.style_bits);
    gpu::PipelineDesc d = render::scene_pipeline_base(key, targets);
    d.name = std::string(name());
    d.fragment_shader = "hatch.frag.spv";
    HatchCoords coords = k.coords;
    if (coords == HatchCoords::Uv && (key.flags & render::KEY_NO_UV) != 0) {
        coords = HatchCoords::Object; // a mesh without UVs: triplanar, chosen automatically
    }
    d.spec_constants.push_back({HATCH_CONSTANT_BLEND, static_cast<std::uint32_t>(k.blend)});
    d.spec_constants.push_back({HATCH_CONSTANT_COORDS, static_cast<std::uint32_t>(coords)});
    HatchCombine combine = HatchCombine::None;
    if (m_combined) {
        combine = k.order == CombineOrder::CelThenHatch ? HatchCombine::CelThenHatch
                                                        : HatchCombine::HatchThenCel;
        d.spec_constants.push_back({HATCH_CONSTANT_CEL_MODE, static_cast<std::uint32_t>(k.cel)});
        if (k.cel == CelModel::Bands) {
            d.spec_constants.push_back(
                {HATCH_CONSTANT_BANDS, std::clamp<std::uint32_t>(k.levels, 1, MAX_BANDS)});
        } else {
            d.spec_constants.push_back(
                {HATCH_CONSTANT_SHADES, std::clamp<std::uint32_t>(k.levels, 1, MAX_SHADES)});
        }
    }
    d.spec_constants.push_back({HATCH_CONSTANT_COMBINE, static_cast<std::uint32_t>(combine)});
    // Hatching alone and with cel-bands read the base colour only encoded; cel-rgb and cel-hsl
    // light the linear one.
    if (!m_combined || k.cel == CelModel::Bands) {
        render::encode_base_per_vertex(key, d);
    }
    return d;
}

Result<void> HatchStyle::prepare_gpu(render::Renderer& renderer) const {
    return m_tams->upload(renderer);
}

void add_hatch_styles(std::vector<std::unique_ptr<render::StyleProgram>>& programs) {
    auto tams = std::make_shared<TamSet>();
    programs.push_back(std::make_unique<HatchStyle>(tams, false));
    programs.push_back(std::make_unique<HatchStyle>(tams, true));
}

} // namespace ink::styles
