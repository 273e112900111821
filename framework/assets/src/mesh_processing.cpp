#include <ink/assets/mesh_processing.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace ink::assets {
namespace {

constexpr float EPSILON = 1e-20f;

// Accumulates a triangle's unit face normal, weighted by the corner angle, onto each corner.
template <class Add>
void for_each_weighted_corner(const scene::MeshData& mesh, Add&& add) {
    const auto& v = mesh.vertices;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::array<std::uint32_t, 3> idx = {mesh.indices[t], mesh.indices[t + 1],
                                                  mesh.indices[t + 2]};
        if (idx[0] >= v.size() || idx[1] >= v.size() || idx[2] >= v.size()) {
            continue;
        }
        const glm::vec3 p[3] = {v[idx[0]].position, v[idx[1]].position, v[idx[2]].position};
        const glm::vec3 face = glm::cross(p[1] - p[0], p[2] - p[0]);
        const float len2 = glm::dot(face, face);
        if (!(len2 > EPSILON) || !std::isfinite(len2)) {
            continue; // degenerate (or overflowing) triangle: no direction to contribute
        }
        const glm::vec3 unit = face / std::sqrt(len2);
        for (int c = 0; c < 3; ++c) {
            const glm::vec3 e1 = p[(c + 1) % 3] - p[c];
            const glm::vec3 e2 = p[(c + 2) % 3] - p[c];
            const float l1 = glm::length(e1);
            const float l2 = glm::length(e2);
            if (!(l1 > 0.0f) || !(l2 > 0.0f)) {
                continue;
            }
            const float angle = std::acos(std::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0f, 1.0f));
            add(idx[static_cast<std::size_t>(c)], unit * angle);
        }
    }
}

glm::vec3 normalized_or(const glm::vec3& v, const glm::vec3& fallback) {
    const float len2 = glm::dot(v, v);
    return len2 > EPSILON && std::isfinite(len2) ? v / std::sqrt(len2) : fallback;
}

// Exact position key; +0.0f folds -0.0 into 0 so mirrored zero coordinates weld.
struct PositionKey {
    std::array<std::uint32_t, 3> bits;
    bool operator==(const PositionKey&) const = default;
};

struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 0xcbf29ce484222325ull;
        for (std::uint32_t b : k.bits) {
            h = (h ^ b) * 0x100000001b3ull;
        }
        return static_cast<std::size_t>(h);
    }
};

PositionKey key_of(const glm::vec3& p) {
    PositionKey key{};
    for (int i = 0; i < 3; ++i) {
        const float f = p[i] + 0.0f;
        std::memcpy(&key.bits[static_cast<std::size_t>(i)], &f, sizeof(float));
    }
    return key;
}

} // namespace

std::vector<std::uint32_t> to_triangle_list(std::span<const std::uint32_t> in, TriangleMode mode) {
    std::vector<std::uint32_t> out;
    if (in.size() < 3) {
        return out;
    }
    switch (mode) {
    case TriangleMode::List:
        out.assign(in.begin(), in.begin() + static_cast<std::ptrdiff_t>(in.size() / 3 * 3));
        break;
    case TriangleMode::Strip:
        // glTF: triangle i is {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}.
        out.reserve((in.size() - 2) * 3);
        for (std::size_t i = 0; i + 2 < in.size(); ++i) {
            out.push_back(in[i]);
            out.push_back(in[i + 1 + i % 2]);
            out.push_back(in[i + 2 - i % 2]);
        }
        break;
    case TriangleMode::Fan:
        // glTF: triangle i is {v_{i+1}, v_{i+2}, v_0}.
        out.reserve((in.size() - 2) * 3);
        for (std::size_t i = 0; i + 2 < in.size(); ++i) {
            out.push_back(in[i + 1]);
            out.push_back(in[i + 2]);
            out.push_back(in[0]);
        }
        break;
    }
    return out;
}

void generate_normals(scene::MeshData& mesh) {
    std::vector<glm::vec3> sum(mesh.vertices.size(), glm::vec3(0.0f));
    for_each_weighted_corner(mesh,
                             [&](std::uint32_t vertex, const glm::vec3& n) { sum[vertex] += n; });
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        mesh.vertices[i].normal = normalized_or(sum[i], glm::vec3(0.0f, 0.0f, 1.0f));
    }
}

void compute_outline_normals(scene::MeshData& mesh) {
    std::unordered_map<PositionKey, std::uint32_t, PositionHash> ids;
    ids.reserve(mesh.vertices.size());
    std::vector<std::uint32_t> id_of(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        auto [it, inserted] = ids.try_emplace(key_of(mesh.vertices[i].position),
                                              static_cast<std::uint32_t>(ids.size()));
        id_of[i] = it->second;
    }
    std::vector<glm::vec3> sum(ids.size(), glm::vec3(0.0f));
    for_each_weighted_corner(
        mesh, [&](std::uint32_t vertex, const glm::vec3& n) { sum[id_of[vertex]] += n; });
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        scene::Vertex& v = mesh.vertices[i];
        v.outline_normal = normalized_or(sum[id_of[i]], v.normal);
    }
}

void compute_bounds(scene::MeshData& mesh) {
    if (mesh.vertices.empty()) {
        mesh.bounds_min = mesh.bounds_max = glm::vec3(0.0f);
        return;
    }
    mesh.bounds_min = mesh.bounds_max = mesh.vertices.front().position;
    for (const scene::Vertex& v : mesh.vertices) {
        mesh.bounds_min = glm::min(mesh.bounds_min, v.position);
        mesh.bounds_max = glm::max(mesh.bounds_max, v.position);
    }
}

void reverse_winding(scene::MeshData& mesh) {
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
    }
}

} // namespace ink::assets
