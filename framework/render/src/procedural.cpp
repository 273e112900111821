#include <ink/render/procedural.hpp>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ink::render {
namespace {

// Bounds of the generated vertices. render sits beside assets, not above it, so it cannot call
// assets::compute_bounds.
void compute_bounds(scene::MeshData& mesh) {
    if (mesh.vertices.empty()) {
        mesh.bounds_min = mesh.bounds_max = glm::vec3(0.0f);
        return;
    }
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (const scene::Vertex& v : mesh.vertices) {
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    mesh.bounds_min = lo;
    mesh.bounds_max = hi;
}

} // namespace

scene::MeshData make_sphere(float radius, int segments, int rings) {
    scene::MeshData m;
    m.name = "sphere";
    m.has_uv = true;
    for (int r = 0; r <= rings; ++r) {
        const float v = static_cast<float>(r) / static_cast<float>(rings);
        const float theta = v * glm::pi<float>();
        for (int s = 0; s <= segments; ++s) {
            const float u = static_cast<float>(s) / static_cast<float>(segments);
            const float phi = u * glm::two_pi<float>();
            glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
            m.vertices.push_back({n * radius, n, n, {u, v}});
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (std::uint32_t r = 0; r < static_cast<std::uint32_t>(rings); ++r) {
        for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
            const std::uint32_t a = r * row + s;
            const std::uint32_t b = a + row;
            // Counter-clockwise seen from outside.
            if (r != 0) {
                m.indices.insert(m.indices.end(), {a, b, a + 1});
            }
            if (r + 1 != static_cast<std::uint32_t>(rings)) {
                m.indices.insert(m.indices.end(), {a + 1, b, b + 1});
            }
        }
    }
    compute_bounds(m);
    return m;
}

scene::MeshData make_torus(float major, float minor, int major_segments, int minor_segments) {
    scene::MeshData m;
    m.name = "torus";
    m.has_uv = true;
    for (int i = 0; i <= major_segments; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(major_segments);
        const float phi = u * glm::two_pi<float>();
        const glm::vec3 centre(std::cos(phi) * major, 0.0f, -std::sin(phi) * major);
        const glm::vec3 out(std::cos(phi), 0.0f, -std::sin(phi));
        for (int j = 0; j <= minor_segments; ++j) {
            const float v = static_cast<float>(j) / static_cast<float>(minor_segments);
            const float theta = v * glm::two_pi<float>();
            const glm::vec3 n =
                out * std::cos(theta) + glm::vec3(0.0f, 1.0f, 0.0f) * std::sin(theta);
            m.vertices.push_back({centre + n * minor, n, n, {u * 4.0f, v}});
        }
    }
    const auto row = static_cast<std::uint32_t>(minor_segments + 1);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(major_segments); ++i) {
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(minor_segments); ++j) {
            const std::uint32_t a = i * row + j;
            const std::uint32_t b = a + row;
            m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    compute_bounds(m);
    return m;
}

scene::MeshData make_cube(float half) {
    scene::MeshData m;
    m.name = "cube";
    m.has_uv = true;
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[6] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                           {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                           {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    for (const Face& f : faces) {
        const auto base = static_cast<std::uint32_t>(m.vertices.size());
        const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const glm::vec2& c : corners) {
            const glm::vec3 p = (f.n + f.u * c.x + f.v * c.y) * half;
            // Every copy of a corner shares the same outline normal: the corner direction.
            m.vertices.push_back({p, f.n, glm::normalize(p), (c + 1.0f) * 0.5f});
        }
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    compute_bounds(m);
    return m;
}

scene::MeshData make_plane(float half, int divisions) {
    scene::MeshData m;
    m.name = "plane";
    m.has_uv = true;
    divisions = std::max(1, divisions);
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    for (int z = 0; z <= divisions; ++z) {
        for (int x = 0; x <= divisions; ++x) {
            const float u = static_cast<float>(x) / static_cast<float>(divisions);
            const float v = static_cast<float>(z) / static_cast<float>(divisions);
            m.vertices.push_back(
                {{(u * 2.0f - 1.0f) * half, 0.0f, (v * 2.0f - 1.0f) * half}, up, up, {u, v}});
        }
    }
    const auto row = static_cast<std::uint32_t>(divisions + 1);
    for (std::uint32_t z = 0; z < static_cast<std::uint32_t>(divisions); ++z) {
        for (std::uint32_t x = 0; x < static_cast<std::uint32_t>(divisions); ++x) {
            const std::uint32_t a = z * row + x;
            const std::uint32_t b = a + row;
            m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    compute_bounds(m);
    return m;
}

scene::MeshData make_torus_knot(int p, int q, float tube, int segments, int sides) {
    scene::MeshData m;
    m.name = "knot";
    m.has_uv = true;
    auto curve = [&](float t) {
        const float r = 0.6f + 0.3f * std::cos(static_cast<float>(q) * t);
        return glm::vec3(r * std::cos(static_cast<float>(p) * t), 0.3f * std::sin(q * t),
                         -r * std::sin(static_cast<float>(p) * t));
    };
    for (int i = 0; i <= segments; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(segments);
        const float t = u * glm::two_pi<float>();
        const glm::vec3 c = curve(t);
        const glm::vec3 tangent = glm::normalize(curve(t + 1e-3f) - curve(t - 1e-3f));
        // A frame that does not twist much: project a fixed up vector.
        glm::vec3 up(0.0f, 1.0f, 0.0f);
        glm::vec3 side = glm::normalize(glm::cross(tangent, up));
        up = glm::cross(side, tangent);
        for (int j = 0; j <= sides; ++j) {
            const float v = static_cast<float>(j) / static_cast<float>(sides);
            const float a = v * glm::two_pi<float>();
            const glm::vec3 n = side * std::cos(a) + up * std::sin(a);
            m.vertices.push_back({c + n * tube, n, n, {u * 8.0f, v}});
        }
    }
    const auto row = static_cast<std::uint32_t>(sides + 1);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(segments); ++i) {
        for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(sides); ++j) {
            const std::uint32_t a = i * row + j;
            const std::uint32_t b = a + row;
            m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    compute_bounds(m);
    return m;
}

scene::MeshData make_cylinder(float radius, float half_height, int segments) {
    scene::MeshData m;
    m.name = "cylinder";
    m.has_uv = true;
    // Side: split from the caps (hard edge); outline normals point away from the axis and the
    // cap, equal for the copies of a rim vertex.
    for (int i = 0; i <= segments; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(segments);
        const float a = u * glm::two_pi<float>();
        const glm::vec3 n(std::cos(a), 0.0f, -std::sin(a));
        for (float y : {-half_height, half_height}) {
            const glm::vec3 outline =
                glm::normalize(n + glm::vec3(0.0f, y > 0 ? 1.0f : -1.0f, 0.0f));
            m.vertices.push_back(
                {n * radius + glm::vec3(0, y, 0), n, outline, {u, y > 0 ? 0.0f : 1.0f}});
        }
    }
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(segments); ++i) {
        const std::uint32_t a = i * 2;
        m.indices.insert(m.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
    }
    for (float y : {-half_height, half_height}) {
        const glm::vec3 n(0.0f, y > 0 ? 1.0f : -1.0f, 0.0f);
        const auto centre = static_cast<std::uint32_t>(m.vertices.size());
        m.vertices.push_back({{0, y, 0}, n, n, {0.5f, 0.5f}});
        for (int i = 0; i <= segments; ++i) {
            const float a =
                static_cast<float>(i) / static_cast<float>(segments) * glm::two_pi<float>();
            const glm::vec3 r(std::cos(a), 0.0f, -std::sin(a));
            m.vertices.push_back({r * radius + glm::vec3(0, y, 0),
                                  n,
                                  glm::normalize(r + n),
                                  {0.5f + 0.5f * r.x, 0.5f + 0.5f * r.z}});
        }
        for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(segments); ++i) {
            const std::uint32_t a = centre + 1 + i;
            if (y > 0) {
                m.indices.insert(m.indices.end(), {centre, a, a + 1});
            } else {
                m.indices.insert(m.indices.end(), {centre, a + 1, a});
            }
        }
    }
    compute_bounds(m);
    return m;
}

std::optional<scene::MeshData> make_named_mesh(std::string_view name, float detail) {
    detail = std::clamp(detail, 0.1f, 16.0f);
    auto n = [detail](int base) {
        return std::max(3, static_cast<int>(std::lround(base * detail)));
    };
    if (name == "sphere") {
        return make_sphere(1.0f, n(64), n(32));
    }
    if (name == "torus") {
        return make_torus(1.0f, 0.4f, n(96), n(48));
    }
    if (name == "cube") {
        return make_cube();
    }
    if (name == "plane") {
        return make_plane(1.0f, n(8));
    }
    if (name == "knot") {
        return make_torus_knot(2, 3, 0.18f, n(256), n(24));
    }
    if (name == "cylinder") {
        return make_cylinder(0.5f, 1.0f, n(48));
    }
    return std::nullopt;
}

} // namespace ink::render
