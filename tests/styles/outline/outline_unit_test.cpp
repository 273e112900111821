// The outline passes without a GPU: what each pass reads and writes, when it runs (only for the
// objects whose ObjectData outline flags ask for it), and the tools' parsers and set_outlines.
#include "outline/edge_pass.hpp"
#include "outline/hull_pass.hpp"

#include <ink/render/frame_scene.hpp>
#include <ink/styles/outline.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace ink;
using render::Target;
using render::target_bit;

// A frame of `flags.size()` objects, one draw each, with these ObjectData::ids.w flags.
render::FrameScene frame_with(const std::vector<std::uint32_t>& flags, float width = 2.0f) {
    render::FrameScene frame;
    for (std::size_t i = 0; i < flags.size(); ++i) {
        render::ObjectData o;
        o.ids.w = flags[i];
        o.outline = {0.0f, 0.0f, 0.0f, width};
        render::DrawItem item;
        item.mesh = MeshHandle{static_cast<std::uint32_t>(i), 1};
        item.object = frame.draws.add_object(o);
        frame.draws.items.push_back(item);
    }
    return frame;
}

TEST(OutlinePasses, ReadAndWriteWhatTheFramePlanNeeds) {
    const styles::HullPass hull;
    const styles::EdgePass edges;
    EXPECT_EQ(hull.name(), "hull");
    EXPECT_EQ(edges.name(), "edges");
    EXPECT_EQ(hull.reads(), target_bit(Target::Depth))
        << "the hull draws over the colour without sampling it and needs no normal or id target";
    EXPECT_NE(hull.writes() & target_bit(Target::Id), 0u) << "it writes ids like any object";
    EXPECT_EQ(edges.reads(), target_bit(Target::Normal) | target_bit(Target::Id))
        << "depth + normal edges do not sample the colour (the scene may draw into the output)";
    EXPECT_EQ(edges.writes(), target_bit(Target::Output)) << "lines go over the composite";
}

TEST(OutlinePasses, SobelEdgesReadTheColourToo) {
    styles::EdgePass edges;
    ecs::World world;
    world.set_resource<styles::EdgeSettings>(
        styles::EdgeSettings{.method = styles::EdgeMethod::Colour});
    render::FrameScene frame = frame_with({render::OUTLINE_EDGES});
    ASSERT_TRUE(edges.prepare(&world, frame));
    EXPECT_EQ(edges.reads(),
              target_bit(Target::Color) | target_bit(Target::Normal) | target_bit(Target::Id));
    world.set_resource<styles::EdgeSettings>(styles::EdgeSettings{});
    ASSERT_TRUE(edges.prepare(&world, frame));
    EXPECT_EQ(edges.reads() & target_bit(Target::Color), 0u);
}

TEST(OutlinePasses, RunOnlyForObjectsThatAskForThem) {
    styles::HullPass hull;
    styles::EdgePass edges;
    render::FrameScene none = frame_with({0u, 0u});
    EXPECT_FALSE(hull.prepare(nullptr, none));
    EXPECT_FALSE(edges.prepare(nullptr, none));
    render::FrameScene one_hull = frame_with({0u, render::OUTLINE_HULL});
    EXPECT_TRUE(hull.prepare(nullptr, one_hull));
    EXPECT_FALSE(edges.prepare(nullptr, one_hull));
    render::FrameScene one_edges = frame_with({render::OUTLINE_EDGES, 0u});
    EXPECT_FALSE(hull.prepare(nullptr, one_edges));
    EXPECT_TRUE(edges.prepare(nullptr, one_edges));
    render::FrameScene empty;
    EXPECT_FALSE(hull.prepare(nullptr, empty));
    EXPECT_FALSE(edges.prepare(nullptr, empty));
}

TEST(OutlinePasses, EdgesTagEachObjectWithItsLineLook) {
    styles::EdgePass edges;
    render::FrameScene frame =
        frame_with({render::OUTLINE_EDGES, render::OUTLINE_HULL, render::OUTLINE_EDGES,
                    render::OUTLINE_EDGES | render::OUTLINE_WORLD, render::OUTLINE_EDGES});
    auto& objects = frame.draws.objects;
    objects[1].ids.w = render::with_id_tag(objects[1].ids.w, 7); // a stale tag is cleared
    objects[4].outline = {1.0f, 0.0f, 0.0f, 2.0f};
    ASSERT_TRUE(edges.prepare(nullptr, frame));
    const auto tag = [&](std::size_t i) { return render::id_target_tag(objects[i].ids.w); };
    EXPECT_EQ(tag(0), 1u);
    EXPECT_EQ(tag(1), 0u) << "no edges, no tag";
    EXPECT_EQ(tag(2), 1u) << "the same look shares a tag";
    EXPECT_EQ(tag(3), 2u) << "world units are another look";
    EXPECT_EQ(tag(4), 3u) << "another colour is another look";
    EXPECT_EQ(objects[3].ids.w & ~render::ID_OBJECT_MASK, 2u << render::ID_OBJECT_BITS);
    EXPECT_EQ(objects[3].ids.w & render::ID_OBJECT_MASK,
              render::OUTLINE_EDGES | render::OUTLINE_WORLD)
        << "the outline flags stay";
    ASSERT_EQ(edges.looks().size(), 3u);
    EXPECT_EQ(edges.looks()[0], glm::vec4(0.0f, 0.0f, 0.0f, 2.0f));
    EXPECT_EQ(edges.looks()[1], glm::vec4(0.0f, 0.0f, 0.0f, -2.0f)) << "negative: world units";
    EXPECT_EQ(edges.looks()[2], glm::vec4(1.0f, 0.0f, 0.0f, 2.0f));
    EXPECT_EQ(render::draw_constants(objects[3], 3).id, 4u | (2u << render::ID_OBJECT_BITS))
        << "the scene pass writes the tag into the id target";
}

TEST(OutlinePasses, LooksPastTheTagsDrawWithTheLastOne) {
    std::vector<std::uint32_t> flags(styles::MAX_EDGE_LOOKS + 5, render::OUTLINE_EDGES);
    render::FrameScene frame = frame_with(flags);
    for (std::size_t i = 0; i < flags.size(); ++i) {
        frame.draws.objects[i].outline.w = 1.0f + static_cast<float>(i) * 0.001f;
    }
    styles::EdgePass edges;
    ASSERT_TRUE(edges.prepare(nullptr, frame));
    EXPECT_EQ(edges.looks().size(), styles::MAX_EDGE_LOOKS);
    EXPECT_EQ(render::id_target_tag(frame.draws.objects.back().ids.w), render::ID_TAG_MAX);
}

TEST(OutlineParsers, MethodsAndColours) {
    std::optional<scene::OutlineMethod> m = scene::OutlineMethod::Hull;
    EXPECT_TRUE(styles::parse_outline_method("none", m));
    EXPECT_FALSE(m.has_value());
    EXPECT_TRUE(styles::parse_outline_method("both", m));
    EXPECT_EQ(m, scene::OutlineMethod::Both);
    EXPECT_TRUE(styles::parse_outline_method("edges", m));
    EXPECT_EQ(m, scene::OutlineMethod::Edges);
    EXPECT_FALSE(styles::parse_outline_method("glow", m));
    styles::EdgeMethod e = styles::EdgeMethod::DepthNormal;
    EXPECT_TRUE(styles::parse_edge_method("colour", e));
    EXPECT_EQ(e, styles::EdgeMethod::Colour);
    EXPECT_FALSE(styles::parse_edge_method("color", e));

    auto c = styles::parse_hex_color("FF8000");
    ASSERT_TRUE(c);
    EXPECT_FLOAT_EQ(c->r, 1.0f);
    EXPECT_FLOAT_EQ(c->g, 128.0f / 255.0f);
    EXPECT_FLOAT_EQ(c->b, 0.0f);
    auto hash = styles::parse_hex_color("#00ff7f");
    ASSERT_TRUE(hash);
    EXPECT_FLOAT_EQ(hash->b, 127.0f / 255.0f);
    for (const char* bad : {"", "12345", "1234567", "GG0000", "00 000"}) {
        auto refused = styles::parse_hex_color(bad);
        ASSERT_FALSE(refused) << bad;
        EXPECT_NE(refused.error().message.find("RRGGBB"), std::string::npos);
    }
}

TEST(OutlineParsers, SetOutlinesGivesOrRemovesEveryRenderablesOutline) {
    ecs::World world;
    const ecs::Entity a = world.create();
    const ecs::Entity b = world.create();
    const ecs::Entity light = world.create();
    world.emplace<scene::Renderable>(a);
    world.emplace<scene::Renderable>(b);
    world.emplace<scene::Light>(light);
    scene::Outline o;
    o.method = scene::OutlineMethod::Edges;
    o.width = 3.0f;
    styles::set_outlines(world, o);
    ASSERT_TRUE(world.has<scene::Outline>(a));
    EXPECT_EQ(world.get<scene::Outline>(b).method, scene::OutlineMethod::Edges);
    EXPECT_FLOAT_EQ(world.get<scene::Outline>(b).width, 3.0f);
    EXPECT_FALSE(world.has<scene::Outline>(light)) << "only what is drawn";
    styles::set_outlines(world, std::nullopt);
    EXPECT_FALSE(world.has<scene::Outline>(a));
    EXPECT_FALSE(world.has<scene::Outline>(b));
}

} // namespace
