#include "accessor_reader.hpp"
#include "builders.hpp"
#include "validate.hpp"

#include <ink/assets/mesh_processing.hpp>

#include <cmath>
#include <numeric>
#include <optional>
#include <string>

namespace ink::assets::detail {
namespace {

// Bytes of geometry still allowed (LoadOptions::max_mesh_bytes).
struct Budget {
    std::uint64_t left;
    bool take(std::uint64_t vertices, std::uint64_t indices) {
        const std::uint64_t bytes =
            vertices * sizeof(scene::Vertex) + indices * sizeof(std::uint32_t);
        if (bytes > left) {
            return false;
        }
        left -= bytes;
        return true;
    }
};

bool finite(const std::vector<float>& values) {
    for (float v : values) {
        if (!std::isfinite(v)) {
            return false;
        }
    }
    return true;
}

int attribute(const tinygltf::Primitive& prim, const char* name) {
    auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
}

std::optional<scene::MeshData> build_primitive(const tinygltf::Model& model,
                                               const JsonPrepass& prepass, int m, int p,
                                               const std::string& path, Budget& budget,
                                               Diagnostics& diag) {
    const tinygltf::Primitive& prim =
        model.meshes[static_cast<std::size_t>(m)].primitives[static_cast<std::size_t>(p)];
    TriangleMode mode = TriangleMode::List;
    switch (prim.mode) {
    case TINYGLTF_MODE_TRIANGLES:
        break;
    case TINYGLTF_MODE_TRIANGLE_STRIP:
        mode = TriangleMode::Strip;
        break;
    case TINYGLTF_MODE_TRIANGLE_FAN:
        mode = TriangleMode::Fan;
        break;
    default:
        diag.warn(path + "/mode", "points and lines are not drawn; primitive skipped");
        return std::nullopt;
    }
    const int position = attribute(prim, "POSITION");
    if (position < 0) {
        diag.warn(path + "/attributes", "no POSITION; primitive skipped");
        return std::nullopt;
    }
    // Refuse before reading: the positions alone may be as large as their buffer.
    if (model.accessors[static_cast<std::size_t>(position)].count >
        budget.left / sizeof(scene::Vertex)) {
        diag.error(path, "geometry over the mesh memory limit (LoadOptions::max_mesh_bytes)");
        return std::nullopt;
    }
    Result<std::vector<float>> positions = read_floats(model, position);
    if (!positions) {
        diag.error(path + "/attributes/POSITION", positions.error().message);
        return std::nullopt;
    }
    if (!finite(*positions)) {
        diag.warn(path + "/attributes/POSITION", "NaN or infinity in positions; primitive dropped");
        return std::nullopt;
    }
    const std::size_t vertex_count = positions->size() / 3;

    const int indices_accessor = prepass.indices_of(m, p, prim.indices);
    std::vector<std::uint32_t> source;
    if (indices_accessor >= 0) {
        Result<std::vector<std::uint32_t>> read = read_uints(model, indices_accessor);
        if (!read) {
            diag.error(path + "/indices", read.error().message);
            return std::nullopt;
        }
        source = std::move(*read);
        const int type = model.accessors[static_cast<std::size_t>(indices_accessor)].componentType;
        const std::uint32_t restart = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 0xFFu
                                      : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                          ? 0xFFFFu
                                          : 0xFFFFFFFFu;
        for (std::size_t i = 0; i < source.size(); ++i) {
            if (source[i] == restart && source[i] < vertex_count) {
                diag.error(path + "/indices", "index " + std::to_string(source[i]) + " at " +
                                                  std::to_string(i) +
                                                  " is the primitive restart value, which glTF "
                                                  "forbids");
                return std::nullopt;
            }
            if (source[i] >= vertex_count) {
                diag.error(path + "/indices",
                           "index " + std::to_string(source[i]) + " at " + std::to_string(i) +
                               " is not below the vertex count " + std::to_string(vertex_count));
                return std::nullopt;
            }
        }
    } else {
        source.resize(vertex_count);
        std::iota(source.begin(), source.end(), 0u);
    }
    if (mode == TriangleMode::List && source.size() % 3 != 0) {
        diag.warn(path, std::to_string(source.size()) +
                            " indices is not a multiple of 3; the partial triangle is dropped");
    }
    const std::uint64_t triangle_indices =
        source.size() < 3
            ? 0
            : (mode == TriangleMode::List ? source.size() / 3 * 3 : (source.size() - 2) * 3);
    if (triangle_indices == 0) {
        diag.warn(path, "too few vertices for a triangle; primitive skipped");
        return std::nullopt;
    }
    if (!budget.take(vertex_count, triangle_indices)) {
        diag.error(path, "geometry over the mesh memory limit (LoadOptions::max_mesh_bytes)");
        return std::nullopt;
    }

    scene::MeshData mesh;
    mesh.indices = to_triangle_list(source, mode);
    std::vector<std::uint32_t>().swap(source);
    mesh.vertices.resize(vertex_count);
    for (std::size_t i = 0; i < vertex_count; ++i) {
        mesh.vertices[i].position = {(*positions)[3 * i], (*positions)[3 * i + 1],
                                     (*positions)[3 * i + 2]};
    }
    bool have_normals = false;
    if (const int normal = attribute(prim, "NORMAL"); normal >= 0) {
        Result<std::vector<float>> normals = read_floats(model, normal);
        if (!normals) {
            diag.error(path + "/attributes/NORMAL", normals.error().message);
            return std::nullopt;
        }
        have_normals = finite(*normals);
        for (std::size_t i = 0; have_normals && i < vertex_count; ++i) {
            const glm::vec3 n{(*normals)[3 * i], (*normals)[3 * i + 1], (*normals)[3 * i + 2]};
            const float len = glm::length(n);
            have_normals = len > 1e-6f;
            mesh.vertices[i].normal = have_normals ? n / len : n;
        }
        if (!have_normals) {
            diag.warn(path + "/attributes/NORMAL", "NaN, infinite or zero normals; regenerated");
        }
    }
    if (const int uv = attribute(prim, "TEXCOORD_0"); uv >= 0) {
        Result<std::vector<float>> uvs = read_floats(model, uv);
        if (!uvs) {
            diag.error(path + "/attributes/TEXCOORD_0", uvs.error().message);
            return std::nullopt;
        }
        mesh.has_uv = finite(*uvs);
        if (mesh.has_uv) {
            for (std::size_t i = 0; i < vertex_count; ++i) {
                mesh.vertices[i].uv = {(*uvs)[2 * i], (*uvs)[2 * i + 1]};
            }
        } else {
            diag.warn(path + "/attributes/TEXCOORD_0", "NaN or infinity in UVs; UVs dropped");
        }
    }
    if (!have_normals) {
        generate_normals(mesh);
    }
    compute_outline_normals(mesh);
    compute_bounds(mesh);
    mesh.material = prim.material;
    const std::string& name = model.meshes[static_cast<std::size_t>(m)].name;
    mesh.name = name.empty() ? "mesh " + std::to_string(m) : name;
    if (model.meshes[static_cast<std::size_t>(m)].primitives.size() > 1) {
        mesh.name += " #" + std::to_string(p);
    }
    return mesh;
}

} // namespace

BuiltMeshes build_meshes(const tinygltf::Model& model, const JsonPrepass& prepass,
                         const LoadOptions& options, Diagnostics& diag) {
    BuiltMeshes out;
    out.of_gltf_mesh.resize(model.meshes.size());
    Budget budget{options.max_mesh_bytes};
    bool targets_warned = false;
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const auto& primitives = model.meshes[m].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            const std::string path = json_path("meshes", m) + "/primitives/" + std::to_string(p);
            std::optional<scene::MeshData> mesh = build_primitive(
                model, prepass, static_cast<int>(m), static_cast<int>(p), path, budget, diag);
            if (diag.failed()) {
                return out;
            }
            if (!primitives[p].targets.empty() && !targets_warned) {
                diag.warn(path + "/targets", "morph targets are ignored (rest shape drawn)");
                targets_warned = true;
            }
            if (mesh) {
                out.of_gltf_mesh[m].push_back(static_cast<std::uint32_t>(out.meshes.size()));
                out.meshes.push_back(std::move(*mesh));
            }
        }
    }
    return out;
}

} // namespace ink::assets::detail
