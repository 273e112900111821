#include "gltf_builder.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

namespace ink::levelgen {
namespace {

constexpr int FLOAT = 5126;
constexpr int UNSIGNED_SHORT = 5123;
constexpr int UNSIGNED_INT = 5125;
constexpr int ARRAY_BUFFER = 34962;
constexpr int ELEMENT_ARRAY_BUFFER = 34963;

// A float as the shortest decimal that reads back as the same float (0.85, not
// 0.8500000238418579), so the JSON stays readable.
double num(float f) {
    char text[32];
    const auto [end, ec] = std::to_chars(text, text + sizeof(text), f);
    return ec == std::errc() ? std::strtod(std::string(text, end).c_str(), nullptr) : f;
}

nlohmann::json vec(const glm::vec3& v) {
    return {num(v.x), num(v.y), num(v.z)};
}

// Accessor bounds exactly as the floats in the buffer (validators compare them bit for bit).
nlohmann::json exact(const glm::vec3& v) {
    return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}

Result<void> write_bytes(const std::filesystem::path& path, const void* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) {
        return error(ErrorKind::InvalidInput, path.string() + ": cannot write");
    }
    return {};
}

} // namespace

glm::quat facing(const glm::vec3& direction) {
    const glm::vec3 f = glm::normalize(direction);
    const glm::vec3 up = std::abs(f.y) > 0.99f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0, 1, 0);
    const glm::vec3 right = glm::normalize(glm::cross(f, up));
    const glm::vec3 true_up = glm::cross(right, f);
    return glm::normalize(glm::quat_cast(glm::mat3(right, true_up, -f)));
}

int GltfBuilder::view(const void* data, std::size_t bytes, int target) {
    while (m_bin.size() % 4 != 0) {
        m_bin.push_back(0);
    }
    const std::size_t offset = m_bin.size();
    const auto* p = static_cast<const std::uint8_t*>(data);
    m_bin.insert(m_bin.end(), p, p + bytes);
    m_views.push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}, {"target", target}});
    return static_cast<int>(m_views.size()) - 1;
}

int GltfBuilder::accessor(int view, int component_type, std::size_t count,
                          const std::string& type) {
    m_accessors.push_back({{"bufferView", view},
                           {"componentType", component_type},
                           {"count", count},
                           {"type", type}});
    return static_cast<int>(m_accessors.size()) - 1;
}

int GltfBuilder::material(const std::string& name, const glm::vec3& color, float roughness) {
    m_materials.push_back({{"name", name},
                           {"pbrMetallicRoughness",
                            {{"baseColorFactor", {num(color.r), num(color.g), num(color.b), 1.0}},
                             {"metallicFactor", 0.0},
                             {"roughnessFactor", num(roughness)}}}});
    return static_cast<int>(m_materials.size()) - 1;
}

int GltfBuilder::mesh(const std::string& name, const scene::MeshData& data, int material) {
    std::vector<float> positions;
    std::vector<float> normals;
    std::vector<float> uvs;
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (const scene::Vertex& v : data.vertices) {
        positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
        const glm::vec3 n = glm::normalize(v.normal);
        normals.insert(normals.end(), {n.x, n.y, n.z});
        uvs.insert(uvs.end(), {v.uv.x, v.uv.y});
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
    }
    const int pos = accessor(view(positions.data(), positions.size() * 4, ARRAY_BUFFER), FLOAT,
                             data.vertices.size(), "VEC3");
    m_accessors[static_cast<std::size_t>(pos)]["min"] = exact(lo);
    m_accessors[static_cast<std::size_t>(pos)]["max"] = exact(hi);
    const int nrm = accessor(view(normals.data(), normals.size() * 4, ARRAY_BUFFER), FLOAT,
                             data.vertices.size(), "VEC3");
    nlohmann::json attributes = {{"POSITION", pos}, {"NORMAL", nrm}};
    if (data.has_uv) {
        attributes["TEXCOORD_0"] = accessor(view(uvs.data(), uvs.size() * 4, ARRAY_BUFFER), FLOAT,
                                            data.vertices.size(), "VEC2");
    }
    int indices = -1;
    if (data.vertices.size() <= 65535) {
        std::vector<std::uint16_t> small(data.indices.begin(), data.indices.end());
        indices = accessor(view(small.data(), small.size() * 2, ELEMENT_ARRAY_BUFFER),
                           UNSIGNED_SHORT, small.size(), "SCALAR");
    } else {
        indices = accessor(view(data.indices.data(), data.indices.size() * 4, ELEMENT_ARRAY_BUFFER),
                           UNSIGNED_INT, data.indices.size(), "SCALAR");
    }
    m_meshes.push_back(
        {{"name", name},
         {"primitives",
          {{{"attributes", attributes}, {"indices", indices}, {"material", material}}}}});
    return static_cast<int>(m_meshes.size()) - 1;
}

int GltfBuilder::light(const std::string& name, LightKind kind, const glm::vec3& color,
                       float intensity) {
    m_lights.push_back({{"name", name},
                        {"type", kind == LightKind::Directional ? "directional" : "point"},
                        {"color", vec(color)},
                        {"intensity", num(intensity)}});
    return static_cast<int>(m_lights.size()) - 1;
}

int GltfBuilder::node(const NodeDesc& desc) {
    nlohmann::json n = {{"name", desc.name}};
    if (desc.mesh >= 0) {
        n["mesh"] = desc.mesh;
    }
    if (desc.translation != glm::vec3(0.0f)) {
        n["translation"] = vec(desc.translation);
    }
    if (desc.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
        const glm::quat q = glm::normalize(desc.rotation);
        n["rotation"] = {num(q.x), num(q.y), num(q.z), num(q.w)};
    }
    if (desc.scale != glm::vec3(1.0f)) {
        n["scale"] = vec(desc.scale);
    }
    if (desc.light >= 0) {
        n["extensions"] = {{"KHR_lights_punctual", {{"light", desc.light}}}};
    }
    if (!desc.extras.is_null()) {
        n["extras"] = desc.extras;
    }
    m_nodes.push_back(n);
    m_has_parent.push_back(false);
    return static_cast<int>(m_nodes.size()) - 1;
}

void GltfBuilder::add_child(int parent, int child) {
    nlohmann::json& p = m_nodes[static_cast<std::size_t>(parent)];
    if (!p.contains("children")) {
        p["children"] = nlohmann::json::array();
    }
    p["children"].push_back(child);
    m_has_parent[static_cast<std::size_t>(child)] = true;
}

nlohmann::json GltfBuilder::document(const std::string& bin_uri) const {
    nlohmann::json roots = nlohmann::json::array();
    for (std::size_t i = 0; i < m_has_parent.size(); ++i) {
        if (!m_has_parent[i]) {
            roots.push_back(i);
        }
    }
    nlohmann::json doc = {
        {"asset", {{"version", "2.0"}, {"generator", "inkwell-levelgen"}}},
        {"scene", 0},
        {"scenes", {{{"name", "level"}, {"nodes", roots}}}},
    };
    // glTF forbids empty arrays: only what the level has.
    const std::pair<const char*, const nlohmann::json*> arrays[] = {{"nodes", &m_nodes},
                                                                    {"meshes", &m_meshes},
                                                                    {"materials", &m_materials},
                                                                    {"accessors", &m_accessors},
                                                                    {"bufferViews", &m_views}};
    for (const auto& [key, array] : arrays) {
        if (!array->empty()) {
            doc[key] = *array;
        }
    }
    if (!m_bin.empty()) {
        doc["buffers"] = {{{"uri", bin_uri}, {"byteLength", m_bin.size()}}};
    }
    if (!m_lights.empty()) {
        doc["extensionsUsed"] = {"KHR_lights_punctual"};
        doc["extensions"] = {{"KHR_lights_punctual", {{"lights", m_lights}}}};
    }
    return doc;
}

Result<void> GltfBuilder::write(const std::filesystem::path& path) const {
    const std::string bin_name = path.stem().string() + ".bin";
    const std::string text = document(bin_name).dump(1) + "\n";
    INK_TRY(write_bytes(path, text.data(), text.size()));
    if (m_bin.empty()) {
        return {};
    }
    return write_bytes(path.parent_path() / bin_name, m_bin.data(), m_bin.size());
}

} // namespace ink::levelgen
