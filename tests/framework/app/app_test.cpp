// The App end to end, headless on lavapipe with validation: entities in, pixels out.
#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/gpu/readback.hpp>
#include <ink/gpu/vulkan/context.hpp>
#include <ink/render/procedural.hpp>
#include <ink/scene/components.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/styles/cel_params.hpp>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>
#include <vector>

namespace {

using namespace ink;

class AppTest : public ::testing::Test {
  protected:
    void SetUp() override {
        m_before = gpu::Context::process_validation_counts().total();
        app::AppOptions options;
        options.size = {320, 180};
        options.validate = true;
        options.pipeline_cache = "none";
        auto created = app::App::create(options);
        if (!created) {
            GTEST_SKIP() << created.error().message;
        }
        m_app = std::move(*created);
        m_app->add_plugin(styles::BuiltinStyles{});
        // The tests read the object ids back: have every frame write them.
        m_app->world().resource<render::FrameScene>().extra_targets = render::TARGET_ID;
    }
    void TearDown() override {
        m_app.reset();
        EXPECT_EQ(gpu::Context::process_validation_counts().total(), m_before);
    }

    ecs::Entity spawn(const scene::MeshData& mesh, glm::vec3 at, glm::vec4 color,
                      const char* style = "plain") {
        auto handle = m_app->renderer().add_mesh(mesh);
        EXPECT_TRUE(handle);
        scene::MaterialData material;
        material.base_color = color;
        auto mat = m_app->renderer().add_material(material);
        EXPECT_TRUE(mat);
        ecs::World& w = m_app->world();
        ecs::Entity e = w.create();
        w.emplace<scene::Transform>(e, scene::Transform{at, glm::quat(1, 0, 0, 0), glm::vec3(1)});
        w.emplace<scene::WorldTransform>(e);
        w.emplace<scene::Renderable>(e, scene::Renderable{*handle, *mat, true});
        w.emplace<scene::Style>(e, scene::Style{*m_app->styles().id_named(style)});
        return e;
    }

    /// The entity index + 1 drawn at an id-target value (0 stays 0): the id target holds the
    /// frame's ObjectData index + 1 (and a tag above it), and that object's ids.x names the
    /// entity.
    std::uint32_t entity_id(std::uint32_t value) {
        const std::uint32_t id = render::id_target_object(value);
        const auto& objects = m_app->world().resource<render::FrameScene>().draws.objects;
        EXPECT_LE(id, objects.size());
        return id == 0 || id > objects.size() ? 0u : objects[id - 1].ids.x;
    }

    /// The id-target value at pixel `px` of a geometry target read back.
    static std::uint32_t id_at(const gpu::HostImage& geometry, std::size_t px) {
        return render::geometry_texel(geometry.bytes.data(), px).id;
    }

    gpu::HostImage read(gpu::ImageId image) {
        auto host = gpu::read_image(m_app->device(), image);
        EXPECT_TRUE(host);
        return host ? *host : gpu::HostImage{};
    }

    std::unique_ptr<app::App> m_app;
    std::uint32_t m_before = 0;
};

TEST_F(AppTest, RendersEntitiesAndWritesTheirIds) {
    ecs::Entity a = spawn(render::make_sphere(), {-1.5f, 0, 0}, {0.9f, 0.2f, 0.2f, 1});
    ecs::Entity b = spawn(render::make_cube(0.8f), {1.5f, 0, 0}, {0.2f, 0.3f, 0.9f, 1});
    ASSERT_TRUE(m_app->prepare());
    ASSERT_TRUE(m_app->run(3));
    const gpu::HostImage ids = read(m_app->renderer().targets().geometry);
    std::set<std::uint32_t> seen;
    for (std::size_t i = 0; i < std::size_t{ids.width} * ids.height; ++i) {
        seen.insert(entity_id(id_at(ids, i)));
    }
    EXPECT_EQ(seen, (std::set<std::uint32_t>{0u, a.index() + 1, b.index() + 1}));
    EXPECT_EQ(m_app->renderer().scene_stats().draws, 2u);
    EXPECT_EQ(m_app->renderer().scene_stats().pipeline_binds, 1u) << "one key: one bind";
}

TEST_F(AppTest, StaticSceneCreatesNoPipelineAfterTheFirstFrame) {
    spawn(render::make_torus(), {0, 0, 0}, {0.8f, 0.5f, 0.2f, 1});
    spawn(render::make_sphere(), {2, 0, 0}, {0.3f, 0.8f, 0.2f, 1});
    ASSERT_TRUE(m_app->prepare());
    ASSERT_TRUE(m_app->run(1));
    const auto after_first = m_app->device().pipelines_created();
    ASSERT_TRUE(m_app->run(10));
    EXPECT_EQ(m_app->device().pipelines_created(), after_first);
}

TEST_F(AppTest, MovingAnEntityMovesItsPixelsNextFrame) {
    ecs::Entity e = spawn(render::make_sphere(0.5f), {-2, 0, 0}, {0.1f, 0.1f, 0.1f, 1});
    spawn(render::make_plane(4.0f), {0, -1, 0}, {0.9f, 0.9f, 0.9f, 1}); // fixes the framing
    ASSERT_TRUE(m_app->prepare());
    ASSERT_TRUE(m_app->run(1));
    auto centroid = [&] {
        const gpu::HostImage ids = read(m_app->renderer().targets().geometry);
        double x = 0;
        double n = 0;
        for (std::uint32_t y = 0; y < ids.height; ++y) {
            for (std::uint32_t px = 0; px < ids.width; ++px) {
                if (entity_id(id_at(ids, std::size_t{y} * ids.width + px)) == e.index() + 1) {
                    x += px;
                    n += 1;
                }
            }
        }
        return n > 0 ? x / n : -1.0;
    };
    const double before = centroid();
    m_app->world().patch<scene::Transform>(e).translation.x = 2.0f;
    ASSERT_TRUE(m_app->run(1));
    const double after = centroid();
    ASSERT_GT(before, 0);
    EXPECT_GT(after, before + 20) << "the sphere moved right on screen";
}

// Issue 6: four styles in one frame bind four pipelines once each; changing one object's Style
// changes that object's pixels only, and compiles nothing (App::prepare prewarmed every style).
TEST_F(AppTest, FourStylesBindFourPipelinesAndAStyleChangeTouchesOnlyItsObject) {
    const char* models[] = {"plain", "cel-rgb", "cel-hsl", "cel-bands"};
    std::vector<ecs::Entity> objects;
    for (int i = 0; i < 4; ++i) {
        objects.push_back(spawn(render::make_sphere(0.8f), {(i - 1.5f) * 2.0f, 0, 0},
                                {0.8f, 0.3f + 0.1f * i, 0.2f, 1}, models[i]));
    }
    // A second plain object: its key equals the first one's, so it adds a draw, not a bind.
    objects.push_back(spawn(render::make_cube(0.4f), {0, 1.5f, 0}, {0.3f, 0.3f, 0.8f, 1}));
    ASSERT_TRUE(m_app->prepare());
    ASSERT_TRUE(m_app->run(2));
    EXPECT_EQ(m_app->renderer().scene_stats().draws, 5u);
    EXPECT_EQ(m_app->renderer().scene_stats().pipeline_binds, 4u) << "one bind per distinct key";
    const gpu::HostImage before = read(m_app->renderer().targets().color);
    const gpu::HostImage ids = read(m_app->renderer().targets().geometry);
    const auto pipelines = m_app->device().pipelines_created();

    m_app->world().emplace_or_replace<scene::Style>(
        objects[0], scene::Style{*m_app->styles().id_named("cel-hsl")});
    m_app->world().emplace_or_replace<styles::CelParams>(objects[0], styles::CelParams{});
    ASSERT_TRUE(m_app->run(1));
    const gpu::HostImage after = read(m_app->renderer().targets().color);
    EXPECT_EQ(m_app->device().pipelines_created(), pipelines) << "style change compiled nothing";

    std::size_t changed_inside = 0;
    std::size_t changed_outside = 0;
    const std::uint32_t target_id = objects[0].index() + 1;
    for (std::size_t px = 0; px < before.bytes.size() / 4; ++px) {
        const bool differs = std::memcmp(&before.bytes[px * 4], &after.bytes[px * 4], 3) != 0;
        if (differs) {
            (entity_id(id_at(ids, px)) == target_id ? changed_inside : changed_outside) += 1;
        }
    }
    EXPECT_GT(changed_inside, 100u) << "the restyled sphere looks different";
    EXPECT_EQ(changed_outside, 0u) << "nothing else changed";
}

// load_model reports every entity it created: the root, each node of the scene (not nodes outside
// it) and the child entity of each primitive of a node that draws several.
TEST_F(AppTest, LoadedModelListsEveryEntityItCreated) {
    std::ifstream in(std::string(INK_SOURCE_DIR) + "/assets/scenes/style-mix.gltf");
    nlohmann::json doc = nlohmann::json::parse(in);
    nlohmann::json& ground = doc["meshes"][4]["primitives"];
    ground.push_back(ground[0]);
    ground[1]["material"] = 0;
    doc["nodes"].push_back({{"name", "outside the scene"}, {"mesh", 0}});
    const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                       ("app-test-" + std::to_string(::getpid()) + ".gltf");
    std::ofstream(path) << doc.dump();
    const std::size_t alive_before = m_app->world().size();
    auto info = app::load_model(*m_app, path);
    std::filesystem::remove(path);
    ASSERT_TRUE(info) << info.error().message;
    // root + 5 scene nodes + 2 primitive children of the ground
    EXPECT_EQ(info->entities.size(), 8u);
    const std::set<ecs::Entity> distinct(info->entities.begin(), info->entities.end());
    EXPECT_EQ(distinct.size(), info->entities.size());
    for (ecs::Entity e : info->entities) {
        EXPECT_TRUE(m_app->world().valid(e));
    }
    EXPECT_EQ(m_app->world().size() - alive_before, info->entities.size());
}

} // namespace
