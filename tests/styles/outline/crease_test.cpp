// The paper's failure modes on a cube seen corner-on (three faces visible, 9 visible edges: 6 on
// the silhouette, 3 inner creases between faces of one colour), on lavapipe with validation:
// the inverted hull draws the 6 silhouette segments and none of the 3 creases; depth + normal
// edges draw all 9 (>= 98% of their pixels) and nothing inside the faces, over every style;
// hull and edges together draw all 9.
#include "outline_harness.hpp"

#include <ink/render/procedural.hpp>

#include <array>
#include <set>

namespace {

using namespace ink;
using test::OutlineTest;

const glm::vec3 MAGENTA(1.0f, 0.0f, 1.0f);
const glm::vec4 ORANGE(0.85f, 0.32f, 0.22f, 1.0f);

using Segment = std::array<glm::vec3, 2>;

// Seen from (+1, +1, +1): the creases meet at the near corner; the silhouette is the hexagon.
const Segment CREASES[] = {{glm::vec3(1, 1, 1), glm::vec3(-1, 1, 1)},
                           {glm::vec3(1, 1, 1), glm::vec3(1, -1, 1)},
                           {glm::vec3(1, 1, 1), glm::vec3(1, 1, -1)}};
const Segment SILHOUETTE[] = {
    {glm::vec3(-1, 1, 1), glm::vec3(-1, 1, -1)}, {glm::vec3(-1, 1, -1), glm::vec3(1, 1, -1)},
    {glm::vec3(1, 1, -1), glm::vec3(1, -1, -1)}, {glm::vec3(1, -1, -1), glm::vec3(1, -1, 1)},
    {glm::vec3(1, -1, 1), glm::vec3(-1, -1, 1)}, {glm::vec3(-1, -1, 1), glm::vec3(-1, 1, 1)}};

// All 9 visible edges.
std::vector<Segment> visible_edges() {
    std::vector<Segment> all(std::begin(CREASES), std::end(CREASES));
    all.insert(all.end(), std::begin(SILHOUETTE), std::end(SILHOUETTE));
    return all;
}

// A pixel as (x, y).
using Pixel = std::pair<int, int>;

class CreaseTest : public OutlineTest {
  protected:
    // The cube corner-on: azimuth 45 deg, elevation asin(1/sqrt 3) puts the eye on the diagonal.
    void make_cube(const char* style = "plain") {
        if (!make_app({640, 480})) {
            GTEST_SKIP() << "no Vulkan device";
        }
        m_cube = spawn(render::make_cube(1.0f), glm::vec3(0.0f), ORANGE, style);
        m_app->world().emplace<scene::Outline>(m_cube, scene::Outline{});
        m_app->world().patch<scene::Outline>(m_cube).enabled = false;
        prepare({7.0f, 40.0f, 45.0f, glm::degrees(std::asin(1.0f / std::sqrt(3.0f)))});
        m_plain = frame(std::string("cube-") + style);
    }
    test::RgbaImage render(scene::OutlineMethod method, float width, const std::string& name) {
        m_app->world().patch<scene::Outline>(m_cube) = test::outline(method, width, MAGENTA);
        return frame(name);
    }

    // The pixels a segment passes through, sampled every 1/8 px; `offset` pixels outward (away
    // from the cube's centre on screen) and `trim` pixels left off its end `b`.
    std::set<Pixel> pixels_of(const Segment& s, float offset = 0.0f, float trim = 0.0f) const {
        const glm::vec2 a = to_pixel(s[0]);
        const glm::vec2 b = to_pixel(s[1]);
        const glm::vec2 centre = to_pixel(glm::vec3(0.0f));
        glm::vec2 normal = glm::normalize(glm::vec2(-(b - a).y, (b - a).x));
        if (glm::dot(normal, (a + b) * 0.5f - centre) < 0.0f) {
            normal = -normal;
        }
        const float length = glm::length(b - a);
        std::set<Pixel> out;
        for (float t = 0.0f; t <= length - trim; t += 0.125f) {
            const glm::vec2 p = a + (b - a) * (t / length) + normal * offset;
            out.insert({static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))});
        }
        return out;
    }

    // A pixel drawn in the line colour: nearer to it than to the frame without outline.
    bool is_line(const test::RgbaImage& img, Pixel p) const {
        const std::uint8_t* a = img.at(p.first, p.second);
        const std::uint8_t* base = m_plain.at(p.first, p.second);
        int to_line = 0;
        int to_base = 0;
        for (int c = 0; c < 3; ++c) {
            const int line = static_cast<int>(MAGENTA[c] * 255.0f);
            to_line += (a[c] - line) * (a[c] - line);
            to_base += (a[c] - base[c]) * (a[c] - base[c]);
        }
        return to_line < to_base;
    }

    // Share of `pixels` drawn as line.
    double covered(const test::RgbaImage& img, const std::set<Pixel>& pixels) const {
        std::size_t n = 0;
        for (const Pixel& p : pixels) {
            n += is_line(img, p) ? 1 : 0;
        }
        return pixels.empty() ? 0.0 : static_cast<double>(n) / static_cast<double>(pixels.size());
    }

    // Line pixels on the cube's faces farther than `margin` pixels from every visible edge.
    std::size_t lines_inside_faces(const test::RgbaImage& img, float margin) const {
        std::vector<std::pair<glm::vec2, glm::vec2>> edges;
        for (const Segment& s : visible_edges()) {
            edges.emplace_back(to_pixel(s[0]), to_pixel(s[1]));
        }
        std::size_t n = 0;
        for (int y = 0; y < img.height; ++y) {
            for (int x = 0; x < img.width; ++x) {
                if (test::is_background(m_plain.at(x, y)) || !is_line(img, {x, y})) {
                    continue;
                }
                const glm::vec2 p(x + 0.5f, y + 0.5f);
                float nearest = 1e9f;
                for (const auto& [a, b] : edges) {
                    const float t =
                        glm::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
                    nearest = std::min(nearest, glm::length(p - (a + (b - a) * t)));
                }
                n += nearest > margin ? 1 : 0;
            }
        }
        return n;
    }

    ecs::Entity m_cube;
    test::RgbaImage m_plain;
};

TEST_F(CreaseTest, HullDrawsTheSilhouetteAndMissesEveryCrease) {
    make_cube();
    if (IsSkipped()) {
        return;
    }
    const float w = 3.0f;
    const test::RgbaImage hull = render(scene::OutlineMethod::Hull, w, "cube-hull");
    for (const Segment& s : SILHOUETTE) {
        // The band lies outside the silhouette: sample it halfway across.
        EXPECT_GE(covered(hull, pixels_of(s, w * 0.5f)), 0.98) << "a silhouette segment";
    }
    for (const Segment& s : CREASES) {
        // Up to where the crease meets the silhouette (and the band around it).
        const std::set<Pixel> crease = pixels_of(s, 0.0f, w + 2.0f);
        ASSERT_GT(crease.size(), 50u);
        EXPECT_EQ(covered(hull, crease), 0.0) << "the paper's failure mode: no crease line";
    }
}

TEST_F(CreaseTest, DepthNormalEdgesDrawEveryVisibleEdgeAndNothingInsideTheFaces) {
    for (const char* style : {"plain", "cel-rgb", "cel-hsl", "cel-bands"}) {
        SCOPED_TRACE(style);
        make_cube(style);
        if (IsSkipped()) {
            return;
        }
        const test::RgbaImage edges =
            render(scene::OutlineMethod::Edges, 2.0f, std::string("cube-edges-") + style);
        std::size_t all = 0;
        double hit = 0.0;
        for (const Segment& s : visible_edges()) {
            const std::set<Pixel> pixels = pixels_of(s);
            const double c = covered(edges, pixels);
            EXPECT_GE(c, 0.95) << "one segment";
            hit += c * static_cast<double>(pixels.size());
            all += pixels.size();
        }
        EXPECT_GE(hit / static_cast<double>(all), 0.98) << "the 9 visible segments";
        EXPECT_EQ(lines_inside_faces(edges, 2.5f), 0u) << "flat faces have no lines";
        // The line colour itself where a line covers a pixel fully: over every style.
        const std::set<Pixel> crease = pixels_of(CREASES[0]);
        std::size_t exact = 0;
        for (const Pixel& p : crease) {
            exact += test::is_color(edges.at(p.first, p.second), MAGENTA) ? 1 : 0;
        }
        EXPECT_GT(exact, crease.size() / 2);
    }
}

TEST_F(CreaseTest, HullAndEdgesTogetherDrawEveryVisibleEdge) {
    make_cube();
    if (IsSkipped()) {
        return;
    }
    const test::RgbaImage both = render(scene::OutlineMethod::Both, 3.0f, "cube-both");
    for (const Segment& s : CREASES) {
        EXPECT_GE(covered(both, pixels_of(s)), 0.98) << "the edges fix the hull's creases";
    }
    for (const Segment& s : SILHOUETTE) {
        EXPECT_GE(covered(both, pixels_of(s, 1.5f)), 0.98) << "and the hull's silhouette";
    }
}

} // namespace
