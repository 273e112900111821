// Unit tests of hatching without a GPU: the tone-selection reference (tam_math), the TAM set
// (loading, validation, packing into array layers and mips), the parser of the hatching keys,
// key bits, style data and pipeline descriptions of hatch and combined.
#include "common/color_math.hpp"
#include "common/tam_math.hpp"
#include "hatch/hatch_style.hpp"

#include <ink/ecs/world.hpp>
#include <ink/render/style_library.hpp>
#include <ink/styles/builtin.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

using namespace ink;
using namespace ink::styles;
using nlohmann::json;

constexpr HatchBlend BLENDS[] = {HatchBlend::TwoTone, HatchBlend::Table1, HatchBlend::SixWay};

TEST(ToneSelection, WeightsSumToOneEverywhereForEveryBlend) {
    for (HatchBlend blend : BLENDS) {
        for (int i = 0; i <= 1000; ++i) {
            const float l = static_cast<float>(i) / 1000.0f;
            const float x = tam_math::ladder(blend, l, 6);
            float sum = 0.0f;
            int nonzero = 0;
            for (int k = 0; k <= 7; ++k) {
                const float w = tam_math::node_weight(x, k);
                sum += w;
                nonzero += w > 0.0f ? 1 : 0;
            }
            ASSERT_NEAR(sum, 1.0f, 1e-5f) << "blend " << static_cast<int>(blend) << " L " << l;
            ASSERT_LE(nonzero, 2) << "at most two adjacent tones mix";
        }
    }
}

TEST(ToneSelection, LaddersRunFromPaperToTheirDarkestNode) {
    EXPECT_FLOAT_EQ(tam_math::ladder(HatchBlend::TwoTone, 1.0f, 6), 0.0f);
    EXPECT_FLOAT_EQ(tam_math::ladder(HatchBlend::TwoTone, 0.0f, 6), 7.0f) << "full ink";
    EXPECT_FLOAT_EQ(tam_math::ladder(HatchBlend::TwoTone, 0.0f, 4), 5.0f);
    EXPECT_FLOAT_EQ(tam_math::ladder(HatchBlend::SixWay, 0.0f, 6), 6.0f) << "the darkest tone";
    EXPECT_FLOAT_EQ(tam_math::ladder(HatchBlend::Table1, 0.0f, 6), 7.0f);
    EXPECT_FLOAT_EQ(tam_math::ladder(HatchBlend::Table1, 1.0f, 6), 0.0f);
    // table1 puts node k exactly at its threshold brightness; two-tone spaces nodes evenly.
    for (int k = 0; k < 8; ++k) {
        EXPECT_NEAR(tam_math::ladder(HatchBlend::Table1, tam_math::TABLE1_BRIGHTNESS[k], 6),
                    static_cast<float>(k), 1e-5f);
        EXPECT_NEAR(tam_math::ladder(HatchBlend::TwoTone, 1.0f - static_cast<float>(k) / 7.0f, 6),
                    static_cast<float>(k), 1e-5f);
    }
    // Monotone: darker pixels never get lighter tones.
    for (HatchBlend blend : BLENDS) {
        float last = -1.0f;
        for (int i = 1000; i >= 0; --i) {
            const float x = tam_math::ladder(blend, static_cast<float>(i) / 1000.0f, 6);
            ASSERT_GE(x, last);
            last = x;
        }
    }
    // Out-of-range lightness (an HDR highlight) clamps.
    EXPECT_FLOAT_EQ(tam_math::ladder(HatchBlend::TwoTone, 1.5f, 6), 0.0f);
}

TEST(ToneSelection, BlendBrightnessInterpolatesNodeTones) {
    const std::vector<float> nodes = {1.0f, 0.9f, 0.7f, 0.5f};
    EXPECT_FLOAT_EQ(tam_math::blend_brightness(0.0f, nodes), 1.0f);
    EXPECT_FLOAT_EQ(tam_math::blend_brightness(1.5f, nodes), 0.8f);
    EXPECT_FLOAT_EQ(tam_math::blend_brightness(3.0f, nodes), 0.5f);
    EXPECT_FLOAT_EQ(tam_math::lightness({0.2f, 0.8f, 0.5f}), 0.5f) << "eq. 8";
    // The tone input: the light's lightness, encoded; for grey light that of the encoded light.
    for (float v : {0.0f, 0.002f, 0.1f, 0.5f, 0.9f, 1.0f}) {
        EXPECT_FLOAT_EQ(tam_math::light_lightness(glm::vec3(v)),
                        tam_math::lightness(color::srgb_encode(glm::vec3(v))));
    }
    EXPECT_FLOAT_EQ(tam_math::light_lightness({0.1f, 0.9f, 0.3f}),
                    color::srgb_encode(glm::vec3(0.5f)).r);
}

TEST(TamSetTest, HoldsTheDefaultTamFirstAndBuiltinsByName) {
    TamSet tams;
    auto cross = tams.add("crosshatch");
    ASSERT_TRUE(cross) << cross.error().message;
    EXPECT_EQ(*cross, 1u);
    EXPECT_EQ(tams.key(TamSet::DEFAULT), "hatch") << "the default TAM loads first";
    EXPECT_EQ(tams.tones(1), 6);
    EXPECT_EQ(tams.first_layer(0), 0u);
    EXPECT_EQ(tams.first_layer(1), 3u) << "ceil((6 + 1) / 3) layers per 6-tone TAM";
    EXPECT_EQ(tams.layers(), 6u);
    auto again = tams.add("crosshatch");
    ASSERT_TRUE(again);
    EXPECT_EQ(*again, 1u) << "registered once";
    auto hatch = tams.add("hatch");
    ASSERT_TRUE(hatch);
    EXPECT_EQ(*hatch, TamSet::DEFAULT);
    const auto dir = tam::default_tam_dir(tam::Style::Stipple);
    auto by_folder = tams.add(dir.string());
    ASSERT_TRUE(by_folder) << by_folder.error().message;
    EXPECT_EQ(*by_folder, 2u);
    const std::vector<float> b = tams.node_brightness(2);
    ASSERT_EQ(b.size(), 8u);
    EXPECT_EQ(b.front(), 1.0f);
    EXPECT_EQ(b.back(), 0.0f);
    for (std::size_t k = 1; k + 1 < b.size(); ++k) {
        EXPECT_LT(b[k], b[k - 1]) << "tones get darker along the ladder";
        EXPECT_NEAR(b[k], 1.0 - 0.8 * static_cast<double>(k) / 6.0, 0.015) << "target tones";
    }
    EXPECT_EQ(tam_layers(1), 1u);
    EXPECT_EQ(tam_layers(2), 1u);
    EXPECT_EQ(tam_layers(3), 2u);
    EXPECT_EQ(tam_layers(32), 11u);
}

TEST(TamSetTest, RefusesUnknownNamesAndMalformedFolders) {
    TamSet tams;
    auto name = tams.add("crosshatched");
    ASSERT_FALSE(name);
    EXPECT_NE(name.error().message.find("neither a TAM name (hatch, crosshatch, stipple, splotch)"),
              std::string::npos)
        << name.error().message;
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("ink-hatch-badtam-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::copy(tam::default_tam_dir(tam::Style::Hatch), dir);
    // An image replaced after generation no longer measures what tam.json records.
    std::filesystem::copy_file(dir / "tone0_64.png", dir / "tone3_64.png",
                               std::filesystem::copy_options::overwrite_existing);
    auto edited = tams.add(dir.string());
    ASSERT_FALSE(edited);
    EXPECT_EQ(edited.error().kind, ErrorKind::InvalidInput);
    EXPECT_NE(edited.error().message.find("tam.json: /images/9/measured"), std::string::npos)
        << edited.error().message;
    std::filesystem::remove(dir / "tone3_64.png");
    auto missing = tams.add(dir.string());
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("tone3_64.png"), std::string::npos)
        << missing.error().message;
    std::ofstream(dir / "tam.json") << "{ not json";
    auto bad_json = tams.add(dir.string());
    ASSERT_FALSE(bad_json);
    EXPECT_NE(bad_json.error().message.find("tam.json: not a JSON object"), std::string::npos)
        << bad_json.error().message;
    auto absent = tams.add((dir / "absent").string());
    ASSERT_FALSE(absent);
    EXPECT_EQ(absent.error().kind, ErrorKind::NotFound);
    std::filesystem::remove_all(dir);
    EXPECT_EQ(tams.size(), 1u) << "only the default TAM";
}

TEST(TamSetTest, PacksFourNodesPerTexelWithMipsFromTheNestedLevels) {
    TamSet tams;
    ASSERT_TRUE(tams.add("stipple"));
    const TamSet::Atlas a = tams.build_atlas();
    EXPECT_EQ(a.size, 256u);
    EXPECT_EQ(a.mips, 9u) << "256 down to 1";
    EXPECT_EQ(a.layers, 6u);
    auto t = tam::load_default_tam(tam::Style::Stipple);
    ASSERT_TRUE(t);
    const auto texel = [&](std::uint32_t mip, std::uint32_t layer, std::size_t i, int c) {
        const std::size_t side = a.size >> mip;
        return a.texels[mip][(layer * side * side + i) * 4 + static_cast<std::size_t>(c)];
    };
    // Layer j of a TAM holds nodes 3j .. 3j + 3: node 0 paper, t + 1 tone t, 7 full ink.
    const std::uint32_t first = tams.first_layer(1);
    for (std::size_t i : {std::size_t{0}, std::size_t{777}, std::size_t{65535}}) {
        EXPECT_EQ(texel(0, first, i, 0), 255);
        for (int c = 1; c < 4; ++c) {
            EXPECT_EQ(texel(0, first, i, c), t->image(c - 1, 3).pixels[i]) << "tone " << c - 1;
        }
        EXPECT_EQ(texel(0, first + 1, i, 0), t->image(2, 3).pixels[i]) << "node 3 repeats";
        EXPECT_EQ(texel(0, first + 2, i, 0), t->image(5, 3).pixels[i]);
        EXPECT_EQ(texel(0, first + 2, i, 1), 0) << "full ink";
        EXPECT_EQ(texel(0, first + 2, i, 3), 0) << "past the end: the last node";
    }
    // Mip m is the generator's level of that size (mip 3 = 32 px = level 0) ...
    EXPECT_EQ(texel(3, first + 1, 100, 2), t->image(4, 0).pixels[100]);
    // ... and below the smallest level a box filter that keeps the tone.
    for (int tone = 0; tone < 6; ++tone) {
        const std::uint32_t layer = first + static_cast<std::uint32_t>((tone + 1) / 3);
        const int c = (tone + 1) % 3;
        double sum = 0.0;
        for (std::size_t i = 0; i < 16 * 16; ++i) {
            sum += texel(4, layer, i, c);
        }
        const double ink = 1.0 - sum / (256.0 * 255.0);
        EXPECT_NEAR(ink, t->image(tone, 0).measured, 0.01) << "tone " << tone << " at 16 px";
        EXPECT_NEAR(1.0 - texel(8, layer, 0, c) / 255.0, t->image(tone, 0).measured, 0.01)
            << "1 px mip";
    }
}

// A 4-tone TAM in a temporary folder (generated small and fast).
std::filesystem::path four_tone_tam() {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("ink-hatch-4tone-" + std::to_string(::getpid()));
    if (!std::filesystem::exists(dir / "tam.json")) {
        tam::TamParams p;
        p.tones = 4;
        p.levels = 2;
        p.size = 64;
        p.candidates = 50;
        auto t = tam::generate_tam(p);
        EXPECT_TRUE(t) << t.error().message;
        EXPECT_TRUE(tam::save_tam(*t, dir));
    }
    return dir;
}

class HatchParsing : public ::testing::Test {
  protected:
    void SetUp() override { ASSERT_TRUE(add_builtin_styles(m_library)); }
    // Parses `keys` as a level object; returns the error ("" when it parsed).
    std::string error_of(const json& keys, ecs::Entity* out = nullptr) {
        JsonReader in(keys, "level.json", "/objects/3");
        auto value = m_library.parse(in);
        if (!value) {
            return value.error().message;
        }
        const ecs::Entity e = m_world.create();
        value->apply(m_world, e);
        if (out != nullptr) {
            *out = e;
        }
        return "";
    }
    const HatchStyle& program(const char* name) {
        return dynamic_cast<const HatchStyle&>(*m_library.find(*m_library.id_named(name)));
    }
    render::StyleLibrary m_library;
    ecs::World m_world;
};

TEST_F(HatchParsing, ReadsEveryKeyIntoHatchParams) {
    ecs::Entity e;
    ASSERT_EQ(error_of({{"style", "hatch"},
                        {"tam", "crosshatch"},
                        {"hatch_scale", 2.5},
                        {"blend", "six-way"},
                        {"coords", "screen"}},
                       &e),
              "");
    const HatchParams& p = m_world.get<HatchParams>(e);
    EXPECT_EQ(program("hatch").tams().key(p.tam), "crosshatch");
    EXPECT_FLOAT_EQ(p.hatch_scale, 2.5f);
    EXPECT_EQ(p.blend, HatchBlend::SixWay);
    EXPECT_EQ(p.coords, HatchCoords::Screen);
    ASSERT_EQ(error_of({{"style", "combined"},
                        {"cel", "bands"},
                        {"bands", 2},
                        {"thresholds", {0.4}},
                        {"band_colors", {{0.2, 0.2, 0.2}, {1, 1, 1}}},
                        {"order", "hatch-then-cel"},
                        {"blend", "table1"}},
                       &e),
              "");
    EXPECT_EQ(m_world.get<CombinedParams>(e).cel, CelModel::Bands);
    EXPECT_EQ(m_world.get<CombinedParams>(e).order, CombineOrder::HatchThenCel);
    EXPECT_EQ(m_world.get<CelParams>(e).bands, 2);
    EXPECT_EQ(m_world.get<HatchParams>(e).blend, HatchBlend::Table1);
}

TEST_F(HatchParsing, BadValuesNameTheFileAndPointer) {
    const std::pair<json, std::string> cases[] = {
        {{{"style", "hatch"}, {"blend", "three-way"}},
         "level.json: /objects/3/blend: must be one of"},
        {{{"style", "hatch"}, {"coords", "world"}},
         "level.json: /objects/3/coords: must be one of"},
        {{{"style", "hatch"}, {"hatch_scale", 0}}, "level.json: /objects/3/hatch_scale: must be"},
        {{{"style", "hatch"}, {"hatch_scale", 5000}},
         "level.json: /objects/3/hatch_scale: must be"},
        {{{"style", "hatch"}, {"tam", 3}}, "level.json: /objects/3/tam: must be a TAM name"},
        {{{"style", "hatch"}, {"tam", "pencil"}},
         "level.json: /objects/3/tam: \"pencil\" is neither a TAM name"},
        {{{"style", "hatch"}, {"tam", "./no-such-tam"}},
         "level.json: /objects/3/tam: " + std::filesystem::absolute("no-such-tam").string() +
             ": no such TAM folder"},
        {{{"style", "combined"}, {"cel", "toon"}}, "level.json: /objects/3/cel: must be one of"},
        {{{"style", "combined"}, {"order", "both"}},
         "level.json: /objects/3/order: must be one of"},
        {{{"style", "combined"}, {"shades", 99}},
         "level.json: /objects/3/shades: must be an integer from 1 to 16, got 99"},
    };
    for (const auto& [keys, want] : cases) {
        const std::string got = error_of(keys);
        EXPECT_NE(got.find(want), std::string::npos) << keys.dump() << "\n got: " << got;
    }
}

TEST_F(HatchParsing, Table1AndSixWayNeedASixToneTam) {
    const std::string dir = four_tone_tam().string();
    ecs::Entity e;
    ASSERT_EQ(error_of({{"style", "hatch"}, {"tam", dir}}, &e), "") << "two-tone: any tone count";
    EXPECT_EQ(program("hatch").tams().tones(m_world.get<HatchParams>(e).tam), 4);
    const std::string got = error_of({{"style", "hatch"}, {"tam", dir}, {"blend", "six-way"}});
    EXPECT_NE(got.find("level.json: /objects/3/blend: six-way needs a TAM of 6 tones"),
              std::string::npos)
        << got;
    EXPECT_NE(got.find("has 4"), std::string::npos) << got;
}

TEST_F(HatchParsing, KeyBitsAndStyleDataComeFromTheParams) {
    const HatchStyle& hatch = program("hatch");
    const HatchStyle& combined = program("combined");
    ecs::Entity e;
    ASSERT_EQ(error_of({{"style", "combined"},
                        {"tam", "stipple"},
                        {"blend", "six-way"},
                        {"coords", "object"},
                        {"cel", "rgb"},
                        {"shades", 7},
                        {"hatch_scale", 3}},
                       &e),
              "");
    const HatchKey k = HatchKey::unpack(combined.key_bits(m_world, e));
    EXPECT_EQ(k.blend, HatchBlend::SixWay);
    EXPECT_EQ(k.coords, HatchCoords::Object);
    EXPECT_EQ(k.cel, CelModel::Rgb);
    EXPECT_EQ(k.levels, 7u);
    render::StyleData data{};
    combined.write_object(m_world, e, data);
    EXPECT_FLOAT_EQ(data[0].x, 3.0f) << "hatch_scale";
    EXPECT_FLOAT_EQ(data[0].y, 0.0f) << "stipple is not uploaded yet: drawn with the default";
    EXPECT_FLOAT_EQ(data[0].z, 7.0f) << "ladder top T + 1";
    EXPECT_FLOAT_EQ(data[1].x, 7.0f) << "the cel data follows from style[1]";
    EXPECT_FLOAT_EQ(data[7].x, styles::color::srgb_encode_fit_inverse(data[2].x))
        << "and ends with its thresholds as linear luminance, in the last row";
    // Defaults without params: two-tone on UVs, combined with cel-hsl n_s = 4.
    const ecs::Entity bare = m_world.create();
    EXPECT_EQ(HatchKey::unpack(hatch.key_bits(m_world, bare)).blend, HatchBlend::TwoTone);
    EXPECT_EQ(hatch.key_bits(m_world, bare), hatch.default_bits());
    const HatchKey d = HatchKey::unpack(combined.default_bits());
    EXPECT_EQ(d.cel, CelModel::Hsl);
    EXPECT_EQ(d.levels, 4u);
    EXPECT_EQ(HatchKey::unpack(k.pack()).pack(), k.pack());
}

std::uint32_t constant(const gpu::PipelineDesc& d, std::uint32_t id) {
    for (const gpu::SpecConstant& c : d.spec_constants) {
        if (c.id == id) {
            return c.value;
        }
    }
    ADD_FAILURE() << "no constant " << id;
    return ~0u;
}

TEST_F(HatchParsing, VariantsAreSpecialisationConstantsAndMeshesWithoutUvsGoTriplanar) {
    const HatchStyle& hatch = program("hatch");
    const HatchStyle& combined = program("combined");
    render::PipelineKey key;
    key.style = *m_library.id_named("hatch");
    HatchKey k;
    k.blend = HatchBlend::Table1;
    key.style_bits = k.pack();
    const gpu::PipelineDesc uv = hatch.specialize(key, render::SceneTargets{});
    EXPECT_EQ(uv.fragment_shader, "hatch.frag.spv");
    EXPECT_EQ(uv.vertex_shader, "mesh.vert.spv");
    EXPECT_EQ(constant(uv, HATCH_CONSTANT_BLEND), 1u);
    EXPECT_EQ(constant(uv, HATCH_CONSTANT_COORDS), 0u) << "a mesh with UVs uses them";
    EXPECT_EQ(constant(uv, HATCH_CONSTANT_COMBINE), 0u);
    key.flags = render::KEY_NO_UV;
    const gpu::PipelineDesc no_uv = hatch.specialize(key, render::SceneTargets{});
    EXPECT_EQ(constant(no_uv, HATCH_CONSTANT_COORDS), 1u) << "no UVs: object-space triplanar";
    k.coords = HatchCoords::Screen;
    key.style_bits = k.pack();
    EXPECT_EQ(constant(hatch.specialize(key, render::SceneTargets{}), HATCH_CONSTANT_COORDS), 2u)
        << "screen coordinates need no UVs";
    k = HatchKey{};
    k.cel = CelModel::Bands;
    k.levels = 3;
    k.order = CombineOrder::HatchThenCel;
    key.flags = 0;
    key.style_bits = k.pack();
    const gpu::PipelineDesc c = combined.specialize(key, render::SceneTargets{});
    EXPECT_EQ(constant(c, HATCH_CONSTANT_COMBINE), 2u);
    EXPECT_EQ(constant(c, HATCH_CONSTANT_CEL_MODE), 2u);
    EXPECT_EQ(constant(c, HATCH_CONSTANT_BANDS), 3u);
    EXPECT_NE(gpu::hash(c), gpu::hash(uv));
    // Hatching alone and with cel-bands read the base colour only encoded (mesh.vert encodes
    // it); cel-rgb and cel-hsl light the linear colour.
    EXPECT_EQ(constant(c, render::SPEC_BASE_ENCODED), 1u);
    EXPECT_EQ(constant(uv, render::SPEC_BASE_ENCODED), 1u);
    k.cel = CelModel::Hsl;
    key.style_bits = k.pack();
    for (const gpu::SpecConstant& s :
         combined.specialize(key, render::SceneTargets{}).spec_constants) {
        EXPECT_NE(s.id, render::SPEC_BASE_ENCODED) << "combined with cel-hsl";
    }
}

TEST_F(HatchParsing, AddTamRegistersFromCode) {
    auto index = add_tam(m_library, "splotch");
    ASSERT_TRUE(index) << index.error().message;
    EXPECT_EQ(program("combined").tams().key(*index), "splotch") << "one set for both styles";
    render::StyleLibrary empty;
    EXPECT_FALSE(add_tam(empty, "splotch"));
}

} // namespace
