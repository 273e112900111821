#include "accessor_reader.hpp"
#include "validate.hpp"

#include <string>

namespace ink::assets::detail {
namespace {

constexpr int FLOAT = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int BYTE = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int UBYTE = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int SHORT = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int USHORT = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int UINT = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

bool is_8_or_16_bit(int component) {
    return component == BYTE || component == UBYTE || component == SHORT || component == USHORT;
}

// Whether an accessor format is allowed for a glTF 2.0 attribute semantic: the core spec
// (3.7.2.1), widened by KHR_mesh_quantization when the file uses it (`quantized`). Returns false
// for known semantics with a wrong format; unknown semantics pass.
bool attribute_format_ok(const std::string& name, const tinygltf::Accessor& a, bool quantized) {
    const bool float_or_norm =
        a.componentType == FLOAT ||
        (a.normalized && (a.componentType == UBYTE || a.componentType == USHORT));
    // KHR_mesh_quantization: positions and UVs in any 8/16-bit type, normalized or not;
    // normals and tangents in normalized signed bytes or shorts.
    const bool any_quantized = quantized && is_8_or_16_bit(a.componentType);
    const bool signed_normalized =
        quantized && a.normalized && (a.componentType == BYTE || a.componentType == SHORT);
    const bool plain_float = a.componentType == FLOAT && !a.normalized;
    if (name == "POSITION") {
        return a.type == TINYGLTF_TYPE_VEC3 && (plain_float || any_quantized);
    }
    if (name == "NORMAL") {
        return a.type == TINYGLTF_TYPE_VEC3 && (plain_float || signed_normalized);
    }
    if (name == "TANGENT") {
        return a.type == TINYGLTF_TYPE_VEC4 && (plain_float || signed_normalized);
    }
    if (name.starts_with("TEXCOORD_")) {
        return a.type == TINYGLTF_TYPE_VEC2 && (float_or_norm || any_quantized);
    }
    if (name.starts_with("COLOR_")) {
        return (a.type == TINYGLTF_TYPE_VEC3 || a.type == TINYGLTF_TYPE_VEC4) && float_or_norm;
    }
    if (name.starts_with("JOINTS_")) {
        return a.type == TINYGLTF_TYPE_VEC4 && !a.normalized &&
               (a.componentType == UBYTE || a.componentType == USHORT);
    }
    if (name.starts_with("WEIGHTS_")) {
        return a.type == TINYGLTF_TYPE_VEC4 && float_or_norm;
    }
    return true;
}

bool known_semantic(const std::string& name) {
    return name == "POSITION" || name == "NORMAL" || name == "TANGENT" ||
           name.starts_with("TEXCOORD_") || name.starts_with("COLOR_") ||
           name.starts_with("JOINTS_") || name.starts_with("WEIGHTS_") || name.starts_with("_");
}

// The accessor behind an attribute or indices, or nullptr after reporting why not.
const tinygltf::Accessor* accessor_ref(const tinygltf::Model& model, const JsonPrepass& prepass,
                                       int index, const std::string& path, Diagnostics& diag) {
    if (!valid_index(index, model.accessors.size())) {
        diag.error(path, "accessor " + std::to_string(index) + " does not exist");
        return nullptr;
    }
    if (auto it = prepass.unknown_type_accessors.find(index);
        it != prepass.unknown_type_accessors.end()) {
        diag.error(path, "accessor " + std::to_string(index) + " has unknown type \"" + it->second +
                             "\"");
        return nullptr;
    }
    return &model.accessors[static_cast<std::size_t>(index)];
}

void validate_primitive(const tinygltf::Model& model, const JsonPrepass& prepass,
                        const tinygltf::Primitive& prim, int mesh, int p, const std::string& path,
                        Diagnostics& diag) {
    if (prim.mode < TINYGLTF_MODE_POINTS || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN) {
        diag.error(path + "/mode", "mode " + std::to_string(prim.mode) + " is not 0..6");
    }
    const bool quantized = prepass.extensions_used.contains("KHR_mesh_quantization");
    std::size_t vertex_count = 0;
    std::string first_attribute;
    for (const auto& [name, index] : prim.attributes) {
        const std::string where = path + "/attributes/" + name;
        const tinygltf::Accessor* a = accessor_ref(model, prepass, index, where, diag);
        if (a == nullptr) {
            continue;
        }
        if (!attribute_format_ok(name, *a, quantized)) {
            std::string why = ", not a format glTF allows for " + name;
            if (!quantized && attribute_format_ok(name, *a, true)) {
                why += " (KHR_mesh_quantization would, but the file does not use it)";
            } else if (!quantized) {
                why += " (nor does KHR_mesh_quantization)";
            }
            diag.error(where, "accessor " + std::to_string(index) + " is " +
                                  format_name(a->type, a->componentType, a->normalized) + why);
        }
        if (!known_semantic(name)) {
            diag.warn(where, "unknown attribute semantic ignored");
        }
        if (first_attribute.empty()) {
            first_attribute = name;
            vertex_count = a->count;
        } else if (a->count != vertex_count) {
            diag.error(where, "count " + std::to_string(a->count) + " differs from " +
                                  first_attribute + " (" + std::to_string(vertex_count) + ")");
        }
    }
    const int indices = prepass.indices_of(mesh, p, prim.indices);
    if (indices >= 0) {
        const std::string where = path + "/indices";
        const tinygltf::Accessor* a = accessor_ref(model, prepass, indices, where, diag);
        if (a != nullptr) {
            if (a->type != TINYGLTF_TYPE_SCALAR || a->normalized ||
                (a->componentType != UBYTE && a->componentType != USHORT &&
                 a->componentType != UINT)) {
                diag.error(where, "accessor " + std::to_string(indices) + " is " +
                                      format_name(a->type, a->componentType, a->normalized) +
                                      "; indices must be SCALAR UNSIGNED_BYTE, _SHORT or _INT");
            } else if (a->bufferView >= 0 &&
                       model.bufferViews[static_cast<std::size_t>(a->bufferView)].byteStride != 0) {
                diag.error(where, "the bufferView of indices must not have byteStride");
            }
        }
    }
    if (prim.material != -1 && !valid_index(prim.material, model.materials.size())) {
        diag.error(path + "/material",
                   "material " + std::to_string(prim.material) + " does not exist");
    }
    for (std::size_t t = 0; t < prim.targets.size(); ++t) {
        for (const auto& [name, index] : prim.targets[t]) {
            accessor_ref(model, prepass, index, path + "/targets/" + std::to_string(t) + "/" + name,
                         diag);
        }
    }
}

void check_texture_ref(const tinygltf::Model& model, int index, const std::string& path,
                       Diagnostics& diag) {
    if (index != -1 && !valid_index(index, model.textures.size())) {
        diag.error(path + "/index", "texture " + std::to_string(index) + " does not exist");
    }
}

} // namespace

void validate_meshes(const tinygltf::Model& model, const JsonPrepass& prepass, Diagnostics& diag) {
    for (std::size_t m = 0; m < model.meshes.size(); ++m) {
        const auto& primitives = model.meshes[m].primitives;
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            validate_primitive(model, prepass, primitives[p], static_cast<int>(m),
                               static_cast<int>(p),
                               json_path("meshes", m) + "/primitives/" + std::to_string(p), diag);
        }
    }
}

void validate_materials(const tinygltf::Model& model, Diagnostics& diag) {
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        const tinygltf::Image& image = model.images[i];
        if (image.bufferView < 0) {
            continue;
        }
        const std::string path = json_path("images", i) + "/bufferView";
        if (!valid_index(image.bufferView, model.bufferViews.size())) {
            diag.error(path, "bufferView " + std::to_string(image.bufferView) + " does not exist");
        } else if (model.bufferViews[static_cast<std::size_t>(image.bufferView)].byteStride != 0) {
            diag.error(path, "an image's bufferView must not have byteStride");
        }
    }
    for (std::size_t i = 0; i < model.textures.size(); ++i) {
        const tinygltf::Texture& texture = model.textures[i];
        const std::string path = json_path("textures", i);
        if (texture.source != -1 && !valid_index(texture.source, model.images.size())) {
            diag.error(path + "/source",
                       "image " + std::to_string(texture.source) + " does not exist");
        }
        if (texture.sampler != -1 && !valid_index(texture.sampler, model.samplers.size())) {
            diag.error(path + "/sampler",
                       "sampler " + std::to_string(texture.sampler) + " does not exist");
        }
    }
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& material = model.materials[i];
        const std::string path = json_path("materials", i);
        check_texture_ref(model, material.pbrMetallicRoughness.baseColorTexture.index,
                          path + "/pbrMetallicRoughness/baseColorTexture", diag);
        check_texture_ref(model, material.pbrMetallicRoughness.metallicRoughnessTexture.index,
                          path + "/pbrMetallicRoughness/metallicRoughnessTexture", diag);
        check_texture_ref(model, material.normalTexture.index, path + "/normalTexture", diag);
        check_texture_ref(model, material.occlusionTexture.index, path + "/occlusionTexture", diag);
        check_texture_ref(model, material.emissiveTexture.index, path + "/emissiveTexture", diag);
    }
}

} // namespace ink::assets::detail
