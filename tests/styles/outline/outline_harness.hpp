#pragma once
// Outline GPU tests: a headless App (built-in styles and outline passes, validation on) with a
// few objects, an orbit camera placed by inkwell-render's own code, and frames read back.
// INK_TEST_IMAGES=<dir> saves every frame a test names.

#include "render_tool.hpp"

#include <ink/app/app.hpp>
#include <ink/test/rgba_image.hpp>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

namespace ink::test {

/// The outline a test gives an object.
scene::Outline outline(scene::OutlineMethod method, float width, glm::vec3 color,
                       scene::OutlineUnit unit = scene::OutlineUnit::Pixels);

/// Whether a pixel is (within 8-bit rounding) the colour `c` (display-referred, 0..1).
bool is_color(const std::uint8_t* p, glm::vec3 c, int tolerance = 3);
/// Paper white, the background.
bool is_background(const std::uint8_t* p);

/// The fixture. make_app() (re)creates the App at a size; spawn() adds objects before
/// prepare(); frame() renders one frame through App::frame() and reads it back.
class OutlineTest : public ::testing::Test {
  protected:
    void SetUp() override;
    void TearDown() override;

    /// A fresh App rendering `size` frames; false (and the test skipped) without a device.
    bool make_app(gpu::Extent size);
    /// A renderable at `at` (scaled), drawn in `style`.
    ecs::Entity spawn(const scene::MeshData& mesh, glm::vec3 at, glm::vec4 color,
                      const char* style = "plain", glm::vec3 scale = glm::vec3(1.0f));
    /// App::prepare(); then the orbit camera (replacing the one placed before).
    void prepare(const render_tool::OrbitCamera& camera = {});
    /// Moves the orbit camera (after prepare()).
    void orbit(const render_tool::OrbitCamera& camera);
    /// One frame, read back; saved as `name`.png under INK_TEST_IMAGES when set.
    RgbaImage frame(const std::string& name = "");
    /// The frame's view-projection (world to clip).
    [[nodiscard]] glm::mat4 view_proj() const;
    /// World point to pixel coordinates (x right, y down; pixel centres at +0.5).
    [[nodiscard]] glm::vec2 to_pixel(glm::vec3 world) const;

    std::unique_ptr<app::App> m_app;
    std::optional<ecs::Entity> m_camera;
    std::uint32_t m_before = 0;
};

} // namespace ink::test
