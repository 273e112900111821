// What the game reads from a glTF level: the spawn point (by name or extras), the collision
// triangles in world space, "collide": false on a node and its children, and clear errors.
#include "level_geometry.hpp"
#include "test_levels.hpp"

#include <ink/assets/gltf_loader.hpp>

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace ink;
using namespace ink::game;
using nlohmann::json;
namespace fs = std::filesystem;

class LevelGeometryTest : public ::testing::Test {
  protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() /
                ("inkwell-level-geometry-" +
                 std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    Result<LevelGeometry> load(const levelgen::GltfBuilder& b) {
        const fs::path path = m_dir / "level.gltf";
        EXPECT_TRUE(b.write(path));
        auto model = assets::load_gltf(path);
        if (!model) {
            return model.error();
        }
        return level_geometry(*model, "level.gltf");
    }

    fs::path m_dir;
};

TEST_F(LevelGeometryTest, SpawnByNameAndCollisionInWorldSpace) {
    levelgen::GltfBuilder b;
    const int mat = b.material("m", glm::vec3(0.5f));
    const int box = b.mesh("box", levelgen::make_box(glm::vec3(-1.0f), glm::vec3(1.0f)), mat);
    levelgen::NodeDesc n;
    n.name = "block";
    n.mesh = box;
    n.translation = {10.0f, 0.0f, 0.0f};
    n.scale = {2.0f, 1.0f, 1.0f};
    b.node(n);
    levelgen::NodeDesc spawn;
    spawn.name = "spawn";
    spawn.translation = {1.0f, 2.0f, 3.0f};
    spawn.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    b.node(spawn);
    auto level = load(b);
    ASSERT_TRUE(level) << level.error().message;
    EXPECT_EQ(level->spawn, glm::vec3(1.0f, 2.0f, 3.0f));
    EXPECT_NEAR(level->spawn_yaw_deg, 90.0f, 1e-3f) << "faces the node's -Z";
    EXPECT_EQ(level->spawn_node, "spawn");
    EXPECT_EQ(level->indices.size(), 36u);
    float lo = 1e9f;
    float hi = -1e9f;
    for (const glm::vec3& v : level->vertices) {
        lo = std::min(lo, v.x);
        hi = std::max(hi, v.x);
    }
    EXPECT_FLOAT_EQ(lo, 8.0f) << "the node's scale and translation applied";
    EXPECT_FLOAT_EQ(hi, 12.0f);
}

TEST_F(LevelGeometryTest, SpawnByExtrasAndCollideFalseHoldsForChildren) {
    levelgen::GltfBuilder b;
    const int mat = b.material("m", glm::vec3(0.5f));
    const int box = b.mesh("box", levelgen::make_box(glm::vec3(-1.0f), glm::vec3(1.0f)), mat);
    levelgen::NodeDesc solid = test::node("solid", box);
    b.node(solid);
    levelgen::NodeDesc ghost = test::node("ghost", box);
    ghost.extras = {{"collide", false}, {"inkwell", {{"style", "cel-hsl"}}}};
    const int g = b.node(ghost);
    levelgen::NodeDesc child = test::node("ghost child", box);
    const int c = b.node(child);
    b.add_child(g, c);
    levelgen::NodeDesc back = test::node("solid again", box);
    back.extras = {{"collide", true}};
    const int s = b.node(back);
    b.add_child(c, s);
    levelgen::NodeDesc start = test::node("start here");
    start.extras = {{"spawn", true}};
    start.translation = {0.0f, 5.0f, 0.0f};
    b.node(start);
    auto level = load(b);
    ASSERT_TRUE(level) << level.error().message;
    EXPECT_EQ(level->spawn_node, "start here");
    EXPECT_EQ(level->spawn.y, 5.0f);
    EXPECT_EQ(level->colliding_nodes, 2u) << "solid, and solid again under the ghost's child";
    EXPECT_EQ(level->ignored_nodes, 2u) << "the ghost and its child";
    EXPECT_EQ(level->indices.size(), 72u);
}

TEST_F(LevelGeometryTest, NoSpawnIsAClearError) {
    levelgen::GltfBuilder b;
    const int mat = b.material("m", glm::vec3(0.5f));
    b.node(test::node("floor",
                      b.mesh("box", levelgen::make_box(glm::vec3(-1.0f), glm::vec3(1.0f)), mat)));
    auto level = load(b);
    ASSERT_FALSE(level);
    EXPECT_EQ(level.error().exit_code(), 2);
    EXPECT_EQ(level.error().message,
              "level.gltf: no spawn point (a node named 'spawn' or with extras \"spawn\": true)");
}

TEST_F(LevelGeometryTest, BadGameExtrasNameTheirPath) {
    for (const json& extras : {json{{"collide", "no"}}, json{{"spawn", 1}}}) {
        levelgen::GltfBuilder b;
        levelgen::NodeDesc spawn = test::node("spawn");
        b.node(spawn);
        levelgen::NodeDesc odd = test::node("odd");
        odd.extras = extras;
        b.node(odd);
        auto level = load(b);
        ASSERT_FALSE(level) << extras.dump();
        EXPECT_EQ(level.error().exit_code(), 2);
        const std::string key = extras.begin().key();
        EXPECT_EQ(level.error().message,
                  "level.gltf: /nodes/1/extras/" + key + ": must be true or false");
    }
}

TEST(SampleLevel, HasASpawnPointAndSolidGround) {
    const fs::path path = fs::path(INK_SOURCE_DIR) / "assets/levels/courtyard.gltf";
    auto model = assets::load_gltf(path);
    ASSERT_TRUE(model) << model.error().message;
    EXPECT_TRUE(model->warnings.empty()) << model->warnings.front();
    auto level = level_geometry(*model, "courtyard.gltf");
    ASSERT_TRUE(level) << level.error().message;
    EXPECT_EQ(level->spawn_node, "spawn");
    EXPECT_GT(level->indices.size() / 3, 5000u);
    EXPECT_GT(level->ignored_nodes, 5u) << "paths and foliage opt out of collision";
}

} // namespace
