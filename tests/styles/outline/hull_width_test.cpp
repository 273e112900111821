// The inverted hull on lavapipe with validation: its silhouette band is `width` pixels wide at
// every distance, field of view, aspect and resolution (w = 1, 2, 4); in world units it shrinks
// with distance as the geometry does; a mirrored object's hull stays outside it; and it never
// shows over its own object.
#include "outline_harness.hpp"

#include <ink/render/procedural.hpp>

#include <cmath>
#include <numbers>

namespace {

using namespace ink;
using test::OutlineTest;

const glm::vec3 MAGENTA(1.0f, 0.0f, 1.0f);
const glm::vec4 ORANGE(0.85f, 0.32f, 0.22f, 1.0f);

// The band of hull pixels around a disc-shaped object: from the areas of the object (any pixel
// neither background nor hull colour) and of object plus hull, as the difference of the radii
// of discs of those areas (exact to a small fraction of a pixel for a disc, unlike a count along
// rays). `stray` counts hull pixels well inside the object's disc.
struct Band {
    double width = 0.0;
    double object_radius = 0.0;
    std::size_t hull = 0;
    std::size_t stray = 0;
};

Band measure_band(const test::RgbaImage& img) {
    std::size_t object = 0;
    double cx = 0.0;
    double cy = 0.0;
    Band b;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            if (test::is_background(p)) {
                continue;
            }
            if (test::is_color(p, MAGENTA)) {
                ++b.hull;
                continue;
            }
            ++object;
            cx += x + 0.5;
            cy += y + 0.5;
        }
    }
    if (object == 0) {
        return b;
    }
    cx /= static_cast<double>(object);
    cy /= static_cast<double>(object);
    const double pi = std::numbers::pi;
    b.object_radius = std::sqrt(static_cast<double>(object) / pi);
    b.width = std::sqrt(static_cast<double>(object + b.hull) / pi) - b.object_radius;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            if (test::is_color(img.at(x, y), MAGENTA) &&
                std::hypot(x + 0.5 - cx, y + 0.5 - cy) < b.object_radius - 1.5) {
                ++b.stray;
            }
        }
    }
    return b;
}

TEST_F(OutlineTest, HullBandIsItsWidthInPixelsAtEveryDistanceFovAspectAndResolution) {
    // Two aspects (16:9, 4:3), three resolutions each.
    const gpu::Extent sizes[] = {{320, 180}, {640, 360}, {1280, 720},
                                 {240, 180}, {480, 360}, {960, 720}};
    const float distances[] = {5.0f, 8.0f, 14.0f, 25.0f};
    const float fovs[] = {30.0f, 60.0f, 90.0f};
    const float widths[] = {1.0f, 2.0f, 4.0f};
    double worst = 0.0;
    int cases = 0;
    for (const gpu::Extent size : sizes) {
        if (!make_app(size)) {
            GTEST_SKIP() << "no Vulkan device";
        }
        // Fine enough that the polygon's silhouette is within 0.1 px of the sphere's.
        const ecs::Entity sphere =
            spawn(render::make_sphere(1.0f, 128, 64), glm::vec3(0.0f), ORANGE);
        m_app->world().emplace<scene::Outline>(
            sphere, test::outline(scene::OutlineMethod::Hull, 1.0f, MAGENTA));
        prepare();
        for (const float distance : distances) {
            for (const float fov : fovs) {
                orbit({distance, fov, 20.0f, 10.0f});
                for (const float w : widths) {
                    m_app->world().patch<scene::Outline>(sphere).width = w;
                    const std::string name = "hull-" + std::to_string(size.width) + "x" +
                                             std::to_string(size.height) + "-d" +
                                             std::to_string(static_cast<int>(distance)) + "-fov" +
                                             std::to_string(static_cast<int>(fov)) + "-w" +
                                             std::to_string(static_cast<int>(w));
                    const Band b = measure_band(frame(name));
                    EXPECT_NEAR(b.width, w, 0.5)
                        << name << ": object radius " << b.object_radius << " px";
                    EXPECT_EQ(b.stray, 0u) << name << ": hull pixels over the object";
                    worst = std::max(worst, std::abs(b.width - w));
                    ++cases;
                }
            }
        }
    }
    EXPECT_EQ(cases, 6 * 4 * 3 * 3);
    std::printf("hull band: %d cases, largest |band - width| = %.3f px\n", cases, worst);
}

TEST_F(OutlineTest, HullInWorldUnitsIsThatMuchGeometryAndShrinksWithDistance) {
    if (!make_app({640, 360})) {
        GTEST_SKIP() << "no Vulkan device";
    }
    const ecs::Entity sphere = spawn(render::make_sphere(1.0f, 128, 64), glm::vec3(0.0f), ORANGE);
    m_app->world().emplace<scene::Outline>(
        sphere,
        test::outline(scene::OutlineMethod::Hull, 0.1f, MAGENTA, scene::OutlineUnit::World));
    prepare();
    const float fov = 60.0f;
    double bands[2] = {0.0, 0.0};
    const float distances[2] = {5.0f, 10.0f};
    for (int i = 0; i < 2; ++i) {
        orbit({distances[i], fov, 0.0f, 0.0f});
        const Band b = measure_band(frame("hull-world-d" + std::to_string(i)));
        // The silhouette radius of a sphere of radius r at distance d, in pixels.
        const auto radius_px = [&](float r) {
            return std::tan(std::asin(r / distances[i])) / std::tan(glm::radians(fov) * 0.5f) *
                   180.0;
        };
        EXPECT_NEAR(b.width, radius_px(1.1f) - radius_px(1.0f), 0.5) << "d = " << distances[i];
        EXPECT_EQ(b.stray, 0u);
        bands[i] = b.width;
    }
    EXPECT_NEAR(bands[1] / bands[0], 0.5, 0.08) << "twice as far, half as wide";
}

TEST_F(OutlineTest, MirroredObjectsHullStaysOutside) {
    if (!make_app({640, 360})) {
        GTEST_SKIP() << "no Vulkan device";
    }
    // A negative determinant flips the winding: the hull must cull the other faces too.
    const ecs::Entity sphere = spawn(render::make_sphere(1.0f, 128, 64), glm::vec3(0.0f), ORANGE,
                                     "plain", glm::vec3(-1.0f, 1.0f, 1.0f));
    m_app->world().emplace<scene::Outline>(
        sphere, test::outline(scene::OutlineMethod::Hull, 3.0f, MAGENTA));
    prepare({6.0f, 50.0f, 30.0f, 20.0f});
    const Band b = measure_band(frame("hull-mirrored"));
    EXPECT_GT(b.object_radius, 50.0) << "the sphere is drawn";
    EXPECT_NEAR(b.width, 3.0, 0.5);
    EXPECT_EQ(b.stray, 0u) << "no hull over the mirrored object";
}

} // namespace
