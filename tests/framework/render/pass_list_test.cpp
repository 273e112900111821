// The frame as a list of passes and the style library's frozen fallback, on lavapipe with
// validation: a pass added through the public API is planned, timed under its name and sees the
// targets it reads; targets no running pass reads are not written; a key missing from a frozen
// library draws with the nearest prewarmed pipeline and compiles nothing.
#include "render_fixture.hpp"

#include <ink/gpu/readback.hpp>

#include <gtest/gtest.h>

#include <cstring>

namespace {

using namespace ink;

// A pass that reads the normal, id and depth targets and records nothing (what an edge pass
// looks like to the planner); `wanted` switches it on and off per frame.
class ProbePass final : public render::RenderPass {
  public:
    [[nodiscard]] std::string_view name() const override { return "probe"; }
    [[nodiscard]] render::TargetSet reads() const override {
        return render::target_bit(render::Target::Normal) | render::target_bit(render::Target::Id) |
               render::target_bit(render::Target::Depth);
    }
    [[nodiscard]] render::TargetSet writes() const override { return 0; }
    bool prepare(const ecs::World* /*world*/, render::FrameScene& /*frame*/) override {
        return wanted;
    }
    Result<void> record(render::PassContext& ctx) override {
        ++recorded;
        saw_targets = ctx.targets.geometry.valid();
        return {};
    }
    bool wanted = true;
    int recorded = 0;
    bool saw_targets = false;
};

class PassList : public test::RenderTest {};

TEST_F(PassList, TargetsAreWrittenOnlyWhenARunningPassReadsThem) {
    gpu::OffscreenPresenter presenter(device(), {160, 90});
    EXPECT_EQ(m_renderer->pass_names(), (std::vector<std::string>{"scene", "composite", "hud"}));
    ASSERT_TRUE(frame(presenter, nullptr, true));
    EXPECT_EQ(m_frame.plan.scene_targets, 0u) << "no pass reads normal or id";
    EXPECT_FALSE(m_frame.plan.depth_read);
    EXPECT_FALSE(m_renderer->targets().geometry.valid()) << "never created, never written";

    auto probe = std::make_unique<ProbePass>();
    ProbePass* p = probe.get();
    m_renderer->add_pass(std::move(probe));
    EXPECT_EQ(m_renderer->pass_names(),
              (std::vector<std::string>{"scene", "probe", "composite", "hud"}));
    const auto layouts = m_renderer->scene_target_layouts();
    const std::uint8_t both = render::TARGET_NORMAL | render::TARGET_ID;
    ASSERT_NE(std::find(layouts.begin(), layouts.end(), both), layouts.end());
    // Prewarm the torus's key in the new layout (App::prepare does this from the layouts).
    render::PipelineKey key = m_frame.draws.items[0].key;
    key.targets = both;
    m_styles.unfreeze();
    ASSERT_TRUE(m_styles.prewarm(device(), std::span(&key, 1)));
    m_styles.freeze();

    timing::ManualClock clock;
    render::FrameProfiler profiler(clock, device().info(), m_renderer->pass_names());
    ASSERT_TRUE(frame(presenter, &profiler, true));
    EXPECT_EQ(m_frame.plan.scene_targets, both);
    EXPECT_TRUE(m_frame.plan.depth_read);
    EXPECT_EQ(p->recorded, 1);
    EXPECT_TRUE(p->saw_targets);
    EXPECT_EQ(m_styles.fallbacks(), 0u) << "the prewarmed layout was used";
    // The scene pass wrote the normals and ids the probe reads.
    auto geometry = gpu::read_image(device(), m_renderer->targets().geometry);
    ASSERT_TRUE(geometry);
    std::size_t torus = 0;
    for (std::size_t i = 0; i < std::size_t{geometry->width} * geometry->height; ++i) {
        const render::GeometryTexel t = render::geometry_texel(geometry->bytes.data(), i);
        const bool on_torus = t.id == 1u;
        torus += on_torus ? 1 : 0;
        if (on_torus) {
            EXPECT_NEAR(glm::length(t.normal), 1.0f, 2e-3f) << "a unit view normal";
            EXPECT_GT(t.depth, 0.0f) << "in front of the camera";
        }
    }
    EXPECT_GT(torus, 500u);
    const std::vector<std::string>& timed = profiler.pass_names();
    EXPECT_NE(std::find(timed.begin(), timed.end(), "probe"), timed.end())
        << "the profiler times the new pass by its name";
    const auto stamps = m_renderer->pass_timestamps();
    if (device().info().timestamps) {
        EXPECT_NE(stamps[1], UINT32_MAX) << "the probe owns a timestamp pair";
    }

    // Switched off for a frame: it does not run, and the targets are not written.
    p->wanted = false;
    ASSERT_TRUE(frame(presenter, nullptr, true));
    EXPECT_EQ(p->recorded, 1);
    EXPECT_EQ(m_frame.plan.scene_targets, 0u);
    EXPECT_EQ(m_renderer->pass_timestamps()[1], UINT32_MAX);
}

TEST_F(PassList, FrozenLibraryDrawsWithTheNearestPrewarmedPipelineAndCompilesNothing) {
    const scene::StyleId hsl = *m_styles.id_named("cel-hsl");
    const scene::StyleId rgb = *m_styles.id_named("cel-rgb");
    render::PipelineKey hsl4;
    hsl4.style = hsl;
    hsl4.style_bits = 4;
    m_styles.unfreeze();
    ASSERT_TRUE(m_styles.prewarm(device(), std::span(&hsl4, 1)));
    m_styles.freeze();
    auto prewarmed = m_styles.pipeline(device(), hsl4);
    ASSERT_TRUE(prewarmed);
    const std::uint64_t created = device().pipelines_created();
    EXPECT_EQ(m_styles.fallbacks(), 0u);

    render::PipelineKey hsl7 = hsl4;
    hsl7.style_bits = 7;
    auto near = m_styles.pipeline(device(), hsl7);
    ASSERT_TRUE(near);
    EXPECT_EQ(*near, *prewarmed) << "the same style with its default bits";
    EXPECT_EQ(m_styles.fallbacks(), 1u);

    render::PipelineKey plain;
    render::PipelineKey rgb5;
    rgb5.style = rgb;
    rgb5.style_bits = 5;
    auto fallback = m_styles.pipeline(device(), rgb5);
    ASSERT_TRUE(fallback);
    EXPECT_EQ(*fallback, *m_styles.pipeline(device(), plain)) << "else the default style";
    EXPECT_EQ(device().pipelines_created(), created) << "a frozen library compiles nothing";

    m_styles.unfreeze();
    auto compiled = m_styles.pipeline(device(), rgb5);
    ASSERT_TRUE(compiled);
    EXPECT_NE(*compiled, *fallback);
    EXPECT_EQ(device().pipelines_created(), created + 1);

    render::PipelineKey unknown;
    unknown.style = 200;
    auto refused = m_styles.pipeline(device(), unknown);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().message.find("not registered"), std::string::npos);
}

} // namespace
