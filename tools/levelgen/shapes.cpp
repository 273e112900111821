#include "shapes.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ink::levelgen {
namespace {

// A planar quad a, b, c, d (counter-clockwise seen from the front), UVs by projection onto two
// of its edges' directions, in metres.
void quad(scene::MeshData& m, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
          const glm::vec3& d) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, d - a));
    const glm::vec3 u = glm::normalize(b - a);
    const glm::vec3 v = glm::cross(n, u);
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (const glm::vec3& p : {a, b, c, d}) {
        m.vertices.push_back({p, n, n, {glm::dot(p, u), glm::dot(p, v)}});
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

// A planar triangle a, b, c (counter-clockwise seen from the front).
void triangle(scene::MeshData& m, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const glm::vec3 u = glm::normalize(b - a);
    const glm::vec3 v = glm::cross(n, u);
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (const glm::vec3& p : {a, b, c}) {
        m.vertices.push_back({p, n, n, {glm::dot(p, u), glm::dot(p, v)}});
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
}

// A disc of `segments` sides at height y facing up (or down), centred on the Y axis.
void disc(scene::MeshData& m, float radius, float y, bool up, int segments) {
    const glm::vec3 n(0.0f, up ? 1.0f : -1.0f, 0.0f);
    const auto centre = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.push_back({{0.0f, y, 0.0f}, n, n, {0.0f, 0.0f}});
    for (int i = 0; i < segments; ++i) {
        const float a = glm::two_pi<float>() * static_cast<float>(i) / static_cast<float>(segments);
        const glm::vec3 p(radius * std::cos(a), y, -radius * std::sin(a));
        m.vertices.push_back({p, n, n, {p.x, p.z}});
    }
    for (int i = 0; i < segments; ++i) {
        const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(i);
        const std::uint32_t b = centre + 1 + static_cast<std::uint32_t>((i + 1) % segments);
        // Counter-clockwise seen from +Y: angles grow counter-clockwise seen from above.
        if (up) {
            m.indices.insert(m.indices.end(), {centre, a, b});
        } else {
            m.indices.insert(m.indices.end(), {centre, b, a});
        }
    }
}

} // namespace

void update_bounds(scene::MeshData& mesh) {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (const scene::Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    mesh.bounds_min = mesh.vertices.empty() ? glm::vec3(0.0f) : lo;
    mesh.bounds_max = mesh.vertices.empty() ? glm::vec3(0.0f) : hi;
}

void append(scene::MeshData& into, const scene::MeshData& part, const glm::vec3& offset) {
    const auto base = static_cast<std::uint32_t>(into.vertices.size());
    for (scene::Vertex v : part.vertices) {
        v.position += offset;
        into.vertices.push_back(v);
    }
    for (const std::uint32_t i : part.indices) {
        into.indices.push_back(base + i);
    }
    into.has_uv = into.has_uv || part.has_uv;
    update_bounds(into);
}

scene::MeshData make_box(const glm::vec3& lo, const glm::vec3& hi) {
    scene::MeshData m;
    m.has_uv = true;
    const glm::vec3 p[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                            {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                            {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
    quad(m, p[4], p[5], p[6], p[7]); // +Z
    quad(m, p[1], p[0], p[3], p[2]); // -Z
    quad(m, p[5], p[1], p[2], p[6]); // +X
    quad(m, p[0], p[4], p[7], p[3]); // -X
    quad(m, p[7], p[6], p[2], p[3]); // +Y
    quad(m, p[0], p[1], p[5], p[4]); // -Y
    update_bounds(m);
    return m;
}

scene::MeshData make_column(float radius, float height, int segments) {
    scene::MeshData m;
    m.has_uv = true;
    for (int i = 0; i <= segments; ++i) {
        const float a = glm::two_pi<float>() * static_cast<float>(i) / static_cast<float>(segments);
        const glm::vec3 n(std::cos(a), 0.0f, -std::sin(a));
        const float u = a * radius;
        m.vertices.push_back({n * radius, n, n, {u, 0.0f}});
        m.vertices.push_back({n * radius + glm::vec3(0.0f, height, 0.0f), n, n, {u, height}});
    }
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(segments); ++i) {
        const std::uint32_t a = 2 * i;
        m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
    }
    disc(m, radius, height, true, segments);
    disc(m, radius, 0.0f, false, segments);
    update_bounds(m);
    return m;
}

scene::MeshData make_cone(float radius, float height, int segments) {
    scene::MeshData m;
    m.has_uv = true;
    const float slant = std::sqrt(radius * radius + height * height);
    for (int i = 0; i < segments; ++i) {
        // One triangle per side with its own apex vertex, normals smooth around.
        const float a0 =
            glm::two_pi<float>() * static_cast<float>(i) / static_cast<float>(segments);
        const float a1 =
            glm::two_pi<float>() * static_cast<float>(i + 1) / static_cast<float>(segments);
        const float am = 0.5f * (a0 + a1);
        auto normal = [&](float a) {
            return glm::normalize(glm::vec3(height * std::cos(a), radius, -height * std::sin(a)));
        };
        const auto base = static_cast<std::uint32_t>(m.vertices.size());
        const glm::vec3 p0(radius * std::cos(a0), 0.0f, -radius * std::sin(a0));
        const glm::vec3 p1(radius * std::cos(a1), 0.0f, -radius * std::sin(a1));
        m.vertices.push_back({p0, normal(a0), normal(a0), {a0 * radius, 0.0f}});
        m.vertices.push_back({p1, normal(a1), normal(a1), {a1 * radius, 0.0f}});
        m.vertices.push_back({{0.0f, height, 0.0f}, normal(am), normal(am), {am * radius, slant}});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    }
    disc(m, radius, 0.0f, false, segments);
    update_bounds(m);
    return m;
}

scene::MeshData make_stairs(int steps, float rise, float run, float width) {
    // A side profile of steps extruded along Z: each step a box down to the ground, so the
    // treads and risers are the visible faces and the inside is closed.
    scene::MeshData m;
    for (int i = 0; i < steps; ++i) {
        const float x0 = run * static_cast<float>(i);
        append(m, make_box({x0, 0.0f, -width * 0.5f},
                           {x0 + run, rise * static_cast<float>(i + 1), width * 0.5f}));
    }
    m.has_uv = true;
    return m;
}

scene::MeshData make_ramp(float length, float height, float width) {
    scene::MeshData m;
    m.has_uv = true;
    const float w = width * 0.5f;
    const glm::vec3 a(0.0f, 0.0f, w);
    const glm::vec3 b(length, 0.0f, w);
    const glm::vec3 c(length, height, w);
    const glm::vec3 a2(0.0f, 0.0f, -w);
    const glm::vec3 b2(length, 0.0f, -w);
    const glm::vec3 c2(length, height, -w);
    quad(m, a2, a, c, c2);   // the slope, facing up and towards -X
    quad(m, b, b2, c2, c);   // the high end, facing +X
    quad(m, a2, b2, b, a);   // the bottom, facing down
    triangle(m, a, b, c);    // side at +Z
    triangle(m, b2, a2, c2); // side at -Z
    update_bounds(m);
    return m;
}

scene::MeshData make_arch_wall(float width, float height, float depth, float opening, float spring,
                               int segments) {
    scene::MeshData m;
    m.has_uv = true;
    const float hw = width * 0.5f;
    const float ho = opening * 0.5f;
    const float hd = depth * 0.5f;
    // The spandrels: arch point i (angle pi * i / n from the right) pairs with point i of the
    // block's outline above the springing (up the right side, across the top, down the left),
    // n a multiple of 4 so the two top corners are partners of arch points.
    const int n = std::max(4, segments / 4 * 4);
    auto arch = [&](int i) {
        const float a = glm::pi<float>() * static_cast<float>(i) / static_cast<float>(n);
        return glm::vec2(ho * std::cos(a), spring + ho * std::sin(a));
    };
    auto outline = [&](int i) {
        const float q = static_cast<float>(n) / 4.0f;
        const float f = static_cast<float>(i);
        if (f <= q) {
            return glm::vec2(hw, spring + (height - spring) * f / q);
        }
        if (f <= 3.0f * q) {
            return glm::vec2(hw - width * (f - q) / (2.0f * q), height);
        }
        return glm::vec2(-hw, height - (height - spring) * (f - 3.0f * q) / q);
    };
    auto front = [&](glm::vec2 p) { return glm::vec3(p.x, p.y, hd); };
    auto back = [&](glm::vec2 p) { return glm::vec3(p.x, p.y, -hd); };
    for (int i = 0; i < n; ++i) {
        const glm::vec2 i0 = arch(i);
        const glm::vec2 i1 = arch(i + 1);
        const glm::vec2 o0 = outline(i);
        const glm::vec2 o1 = outline(i + 1);
        // Counter-clockwise seen from +Z: the arch runs right to left above the outline's
        // inside, so i0 -> o0 -> o1 -> i1.
        quad(m, front(i0), front(o0), front(o1), front(i1));
        quad(m, back(o0), back(i0), back(i1), back(o1));
        // The soffit, facing down into the opening.
        quad(m, back(i0), front(i0), front(i1), back(i1));
    }
    // The piers below the springing, front and back, and the jambs facing the opening.
    for (const float side : {1.0f, -1.0f}) {
        const float x_in = side * ho;
        const float x_out = side * hw;
        const glm::vec2 a(side > 0 ? x_in : x_out, 0.0f);
        const glm::vec2 b(side > 0 ? x_out : x_in, 0.0f);
        const glm::vec2 c(b.x, spring);
        const glm::vec2 d(a.x, spring);
        quad(m, front(a), front(b), front(c), front(d));
        quad(m, back(b), back(a), back(d), back(c));
        const glm::vec2 j0(x_in, 0.0f);
        const glm::vec2 j1(x_in, spring);
        if (side > 0) {
            quad(m, back(j0), front(j0), front(j1), back(j1));
        } else {
            quad(m, front(j0), back(j0), back(j1), front(j1));
        }
        // The pier's foot.
        quad(m, {a.x, 0.0f, -hd}, {b.x, 0.0f, -hd}, {b.x, 0.0f, hd}, {a.x, 0.0f, hd});
    }
    // Outer sides and top of the block.
    const glm::vec3 lo(-hw, 0.0f, -hd);
    const glm::vec3 hi(hw, height, hd);
    quad(m, {hi.x, lo.y, hi.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}); // +X
    quad(m, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}); // -X
    quad(m, {lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}); // +Y
    update_bounds(m);
    return m;
}

} // namespace ink::levelgen
