#pragma once
// Builds a glTF 2.0 document (one .gltf with one .bin beside it) from meshes, materials, nodes
// with extras, and KHR_lights_punctual lights. Used by inkwell-levelgen and by the tests that
// write small levels of their own.

#include <ink/core/result.hpp>
#include <ink/scene/mesh_data.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ink::levelgen {

/// One node as the builder writes it.
struct NodeDesc {
    std::string name;
    int mesh = -1;  ///< index from GltfBuilder::mesh, -1 for none
    int light = -1; ///< index from GltfBuilder::light, -1 for none
    glm::vec3 translation{0.0f};
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f}; ///< w, x, y, z
    glm::vec3 scale{1.0f};
    nlohmann::json extras; ///< null for none
};

/// Kinds of KHR_lights_punctual light.
enum class LightKind : std::uint8_t { Directional, Point };

/// A glTF document under construction.
class GltfBuilder {
  public:
    /// A material of one linear base colour (metallic 0); returns its index.
    int material(const std::string& name, const glm::vec3& color, float roughness = 0.85f);
    /// A mesh of one primitive (POSITION, NORMAL, TEXCOORD_0 when `data.has_uv`, indices);
    /// returns its index.
    int mesh(const std::string& name, const scene::MeshData& data, int material);
    /// A light; returns its index. Point intensity is in candela, directional in lux.
    int light(const std::string& name, LightKind kind, const glm::vec3& color, float intensity);
    /// A node; returns its index. Nodes without a parent are the scene's roots.
    int node(const NodeDesc& node);
    /// Makes `child` a child of `parent` (both from node()).
    void add_child(int parent, int child);

    /// The document, its buffer named `bin_uri`.
    [[nodiscard]] nlohmann::json document(const std::string& bin_uri) const;
    /// The binary buffer.
    [[nodiscard]] const std::vector<std::uint8_t>& buffer() const { return m_bin; }
    /// Writes `path` (.gltf) and the buffer beside it as <stem>.bin.
    Result<void> write(const std::filesystem::path& path) const;

  private:
    int view(const void* data, std::size_t bytes, int target);
    int accessor(int view, int component_type, std::size_t count, const std::string& type);

    nlohmann::json m_materials = nlohmann::json::array();
    nlohmann::json m_meshes = nlohmann::json::array();
    nlohmann::json m_lights = nlohmann::json::array();
    nlohmann::json m_nodes = nlohmann::json::array();
    nlohmann::json m_views = nlohmann::json::array();
    nlohmann::json m_accessors = nlohmann::json::array();
    std::vector<bool> m_has_parent;
    std::vector<std::uint8_t> m_bin;
};

/// The rotation that turns a light's or camera's -Z axis towards `direction`.
glm::quat facing(const glm::vec3& direction);

} // namespace ink::levelgen
