#include "json_prepass.hpp"

#include "data_uri.hpp"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace ink::assets::detail {
namespace {

using nlohmann::json;

// Worst-case bytes tinygltf's structs may take for the arrays a file declares; keeps a file of
// a million `{}` materials (2 KiB each in tinygltf) from becoming gigabytes.
constexpr std::uint64_t PARSE_BUDGET_BYTES = 256ull << 20;

constexpr std::array<std::string_view, 6> SUPPORTED_EXTENSIONS = {
    "KHR_lights_punctual",
    "KHR_materials_unlit",
    "KHR_texture_transform",
    "KHR_materials_emissive_strength",
    "KHR_materials_pbrSpecularGlossiness",
    "KHR_mesh_quantization"};

constexpr std::array<std::string_view, 7> ACCESSOR_TYPES = {"SCALAR", "VEC2", "VEC3", "VEC4",
                                                            "MAT2",   "MAT3", "MAT4"};

std::size_t array_size(const json& doc, const char* key) {
    auto it = doc.find(key);
    return it != doc.end() && it->is_array() ? it->size() : 0;
}

std::uint64_t estimate_parse_bytes(const json& doc, std::uint64_t values) {
    std::uint64_t bytes = values * sizeof(json);
    bytes += array_size(doc, "accessors") * sizeof(tinygltf::Accessor);
    bytes += array_size(doc, "bufferViews") * sizeof(tinygltf::BufferView);
    bytes += array_size(doc, "buffers") * sizeof(tinygltf::Buffer);
    bytes += array_size(doc, "images") * sizeof(tinygltf::Image);
    bytes += array_size(doc, "materials") * sizeof(tinygltf::Material);
    bytes += array_size(doc, "nodes") * sizeof(tinygltf::Node);
    bytes += array_size(doc, "samplers") * sizeof(tinygltf::Sampler);
    bytes += array_size(doc, "scenes") * sizeof(tinygltf::Scene);
    bytes += array_size(doc, "skins") * sizeof(tinygltf::Skin);
    bytes += array_size(doc, "textures") * sizeof(tinygltf::Texture);
    bytes += array_size(doc, "cameras") * sizeof(tinygltf::Camera);
    bytes += array_size(doc, "animations") * sizeof(tinygltf::Animation);
    bytes += array_size(doc, "meshes") * sizeof(tinygltf::Mesh);
    if (auto meshes = doc.find("meshes"); meshes != doc.end() && meshes->is_array()) {
        for (const json& mesh : *meshes) {
            if (mesh.is_object()) {
                bytes += array_size(mesh, "primitives") * sizeof(tinygltf::Primitive);
            }
        }
    }
    return bytes;
}

bool check_asset(const json& doc, Diagnostics& diag) {
    auto asset = doc.find("asset");
    if (asset == doc.end() || !asset->is_object()) {
        diag.error("/asset", "missing (every glTF file has an asset object with a version)");
        return false;
    }
    auto version = asset->find("version");
    if (version == asset->end() || !version->is_string()) {
        diag.error("/asset/version", "missing or not a string");
        return false;
    }
    const std::string& text = version->get_ref<const std::string&>();
    if (!text.starts_with("2.")) {
        diag.error("/asset/version", "glTF version \"" + text + "\"; Inkwell reads glTF 2.x");
        return false;
    }
    return true;
}

void check_extensions(const json& doc, JsonPrepass& out, Diagnostics& diag) {
    if (auto used = doc.find("extensionsUsed"); used != doc.end() && used->is_array()) {
        for (const json& name : *used) {
            if (name.is_string()) {
                out.extensions_used.insert(name.get<std::string>());
            }
        }
    }
    auto required = doc.find("extensionsRequired");
    if (required == doc.end() || !required->is_array()) {
        return;
    }
    for (std::size_t i = 0; i < required->size(); ++i) {
        const json& name = (*required)[i];
        if (name.is_string() && !is_supported_extension(name.get_ref<const std::string&>())) {
            diag.error(json_path("extensionsRequired", i),
                       "requires " + name.get<std::string>() + ", which Inkwell does not support",
                       ErrorKind::Unsupported);
        }
    }
}

// Checks a data: URI and rewrites it as base64 when tinygltf would not decode it (it would
// take the URI for a file name). Returns the decoded size, nullopt after an error.
std::optional<std::uint64_t> normalize_data_uri(json& uri, const std::string& path, bool& changed,
                                                Diagnostics& diag) {
    const std::string& text = uri.get_ref<const std::string&>();
    const std::optional<DataUri> parts = parse_data_uri(text);
    const std::optional<std::uint64_t> size = parts ? decoded_size(*parts) : std::nullopt;
    if (!size) {
        diag.error(path, "malformed data: URI");
        return std::nullopt;
    }
    if (!tinygltf_decodes(text)) {
        const std::optional<std::vector<unsigned char>> bytes = decode(*parts);
        const std::string media = parts->media_type.starts_with("image/")
                                      ? std::string(parts->media_type)
                                      : std::string("application/octet-stream");
        std::string rewritten = "data:";
        rewritten.append(media).append(";base64,").append(base64_encode(*bytes));
        uri = std::move(rewritten);
        changed = true;
    }
    return size;
}

// Whether some bufferView names buffer `index`.
bool buffer_in_use(const json& doc, std::size_t index) {
    auto views = doc.find("bufferViews");
    if (views == doc.end() || !views->is_array()) {
        return false;
    }
    return std::any_of(views->begin(), views->end(), [&](const json& view) {
        if (!view.is_object()) {
            return false;
        }
        auto buffer = view.find("buffer");
        return buffer != view.end() && buffer->is_number_unsigned() &&
               buffer->get<std::uint64_t>() == index;
    });
}

void check_buffers(json& doc, bool glb, std::optional<std::uint64_t> bin_bytes,
                   const FolderJail& jail, const LoadOptions& options, bool& changed,
                   Diagnostics& diag) {
    auto buffers = doc.find("buffers");
    if (buffers == doc.end() || !buffers->is_array()) {
        return;
    }
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        json& buffer = (*buffers)[i];
        const std::string path = json_path("buffers", i);
        if (!buffer.is_object()) {
            diag.error(path, "not an object");
            continue;
        }
        auto length = buffer.find("byteLength");
        // An integer, possibly written as 12.0 (valid JSON for an integer-valued number).
        const double value =
            length != buffer.end() && length->is_number() ? length->get<double>() : 0.0;
        if (!(value >= 1.0) || value != std::floor(value) || value > 9.0e15) {
            diag.error(path + "/byteLength", "missing, not an integer, or less than 1");
            continue;
        }
        const auto byte_length = static_cast<std::uint64_t>(value);
        if (byte_length > options.max_buffer_bytes) {
            diag.error(path + "/byteLength", std::to_string(byte_length) + " bytes is over the " +
                                                 std::to_string(options.max_buffer_bytes) +
                                                 "-byte buffer limit");
            continue;
        }
        auto uri = buffer.find("uri");
        if (uri == buffer.end() && glb && i != 0 && !buffer_in_use(doc, i)) {
            // A placeholder (glTF 2.0, 5.10): nothing reads it. tinygltf would look for its bytes
            // in the BIN chunk; its copy gets one byte instead.
            diag.warn(path, "no uri and no bufferView uses it; ignored");
            buffer["uri"] = "data:application/octet-stream;base64,AA==";
            buffer["byteLength"] = 1;
            changed = true;
            continue;
        }
        if (uri == buffer.end()) {
            if (!glb) {
                diag.error(path, "no uri, and the file is not a GLB: the buffer has no bytes");
            } else if (i != 0) {
                diag.error(path, "no uri; only buffer 0 may use the GLB BIN chunk");
            } else if (!bin_bytes) {
                diag.error(path, "no uri, and the GLB has no BIN chunk");
            } else if (byte_length > *bin_bytes) {
                diag.error(path + "/byteLength", std::to_string(byte_length) +
                                                     " exceeds the BIN chunk (" +
                                                     std::to_string(*bin_bytes) + " bytes)");
            } else if (*bin_bytes - byte_length > 3) {
                diag.warn(path + "/byteLength", "the BIN chunk is " +
                                                    std::to_string(*bin_bytes - byte_length) +
                                                    " bytes longer than the buffer");
            }
            continue;
        }
        if (!uri->is_string()) {
            diag.error(path + "/uri", "not a string");
            continue;
        }
        const std::string& text = uri->get_ref<const std::string&>();
        if (is_data_uri(text)) {
            const std::optional<std::uint64_t> size =
                normalize_data_uri(*uri, path + "/uri", changed, diag);
            if (size && *size != byte_length) {
                diag.error(path, "data: URI holds " + std::to_string(*size) +
                                     " bytes but byteLength is " + std::to_string(byte_length));
            }
            continue;
        }
        Result<std::string> decoded = check_relative_uri(text);
        if (!decoded) {
            diag.error(path + "/uri", "\"" + text + "\": " + decoded.error().message);
            continue;
        }
        if (auto file = jail.resolve(*decoded); !file) {
            diag.error(path + "/uri", "\"" + text + "\": " + file.error().message);
        }
    }
}

void check_images(json& doc, const FolderJail& jail, JsonPrepass& out, bool& changed,
                  Diagnostics& diag) {
    auto images = doc.find("images");
    if (images == doc.end() || !images->is_array()) {
        return;
    }
    for (std::size_t i = 0; i < images->size(); ++i) {
        json& image = (*images)[i];
        if (!image.is_object()) {
            continue; // tinygltf reports it
        }
        auto uri = image.find("uri");
        if (uri == image.end() || !uri->is_string()) {
            continue;
        }
        const std::string& text = uri->get_ref<const std::string&>();
        const std::string path = json_path("images", i) + "/uri";
        if (is_data_uri(text)) {
            normalize_data_uri(*uri, path, changed, diag);
            continue;
        }
        Result<std::string> decoded = check_relative_uri(text);
        if (!decoded) {
            // A URI that tries to leave the folder is an attack, not an authoring slip.
            diag.error(path, "\"" + text + "\": " + decoded.error().message);
            continue;
        }
        if (auto file = jail.resolve(*decoded); !file) {
            if (file.error().kind == ErrorKind::NotFound) {
                diag.warn(path, "\"" + text + "\": file not found; texture dropped");
                out.missing_images.insert(static_cast<int>(i));
            } else {
                diag.error(path, "\"" + text + "\": " + file.error().message);
            }
        }
    }
}

int index_in(const json& object, const char* key) {
    auto it = object.find(key);
    return it != object.end() && it->is_number_unsigned() && it->get<std::uint64_t>() < (1u << 30)
               ? static_cast<int>(it->get<std::uint64_t>())
               : -1;
}

// Images used as a base colour (core or KHR_materials_pbrSpecularGlossiness diffuse).
void find_base_color_images(const json& doc, JsonPrepass& out) {
    auto materials = doc.find("materials");
    auto textures = doc.find("textures");
    if (materials == doc.end() || textures == doc.end() || !materials->is_array() ||
        !textures->is_array()) {
        return;
    }
    auto use = [&](const json& info) {
        const int texture = info.is_object() ? index_in(info, "index") : -1;
        if (texture >= 0 && static_cast<std::size_t>(texture) < textures->size() &&
            (*textures)[static_cast<std::size_t>(texture)].is_object()) {
            const int source = index_in((*textures)[static_cast<std::size_t>(texture)], "source");
            if (source >= 0) {
                out.base_color_images.insert(source);
            }
        }
    };
    for (const json& material : *materials) {
        if (!material.is_object()) {
            continue;
        }
        if (auto pbr = material.find("pbrMetallicRoughness");
            pbr != material.end() && pbr->is_object() && pbr->contains("baseColorTexture")) {
            use((*pbr)["baseColorTexture"]);
        }
        if (auto ext = material.find("extensions"); ext != material.end() && ext->is_object()) {
            if (auto sg = ext->find("KHR_materials_pbrSpecularGlossiness");
                sg != ext->end() && sg->is_object() && sg->contains("diffuseTexture")) {
                use((*sg)["diffuseTexture"]);
            }
        }
    }
}

// Rewrites the two valid constructs tinygltf 2.7.0 refuses; returns whether anything changed.
bool sanitize(json& doc, JsonPrepass& out) {
    bool changed = false;
    auto accessors = doc.find("accessors");
    if (accessors == doc.end() || !accessors->is_array()) {
        return false;
    }
    for (std::size_t i = 0; i < accessors->size(); ++i) {
        json& accessor = (*accessors)[i];
        if (!accessor.is_object()) {
            continue;
        }
        auto type = accessor.find("type");
        if (type != accessor.end() && type->is_string() &&
            std::find(ACCESSOR_TYPES.begin(), ACCESSOR_TYPES.end(),
                      type->get_ref<const std::string&>()) == ACCESSOR_TYPES.end()) {
            out.unknown_type_accessors[static_cast<int>(i)] = type->get<std::string>();
            *type = "SCALAR";
            changed = true;
        }
    }
    auto meshes = doc.find("meshes");
    if (meshes == doc.end() || !meshes->is_array()) {
        return changed;
    }
    for (std::size_t m = 0; m < meshes->size(); ++m) {
        json& mesh = (*meshes)[m];
        auto primitives = mesh.is_object() ? mesh.find("primitives") : mesh.end();
        if (!mesh.is_object() || primitives == mesh.end() || !primitives->is_array()) {
            continue;
        }
        for (std::size_t p = 0; p < primitives->size(); ++p) {
            json& primitive = (*primitives)[p];
            auto indices = primitive.is_object() ? primitive.find("indices") : primitive.end();
            if (!primitive.is_object() || indices == primitive.end() ||
                !indices->is_number_unsigned() ||
                indices->get<std::uint64_t>() >= accessors->size()) {
                continue;
            }
            const auto index = indices->get<std::size_t>();
            const json& accessor = (*accessors)[index];
            if (accessor.is_object() && !accessor.contains("bufferView")) {
                out.detached_indices[{static_cast<int>(m), static_cast<int>(p)}] =
                    static_cast<int>(index);
                primitive.erase("indices");
                changed = true;
            }
        }
    }
    return changed;
}

} // namespace

bool is_supported_extension(std::string_view name) {
    return std::find(SUPPORTED_EXTENSIONS.begin(), SUPPORTED_EXTENSIONS.end(), name) !=
           SUPPORTED_EXTENSIONS.end();
}

std::optional<std::uint64_t> scan_json(std::string_view text, const LoadOptions& options,
                                       Diagnostics& diag) {
    if (text.size() > options.max_json_bytes) {
        diag.error("JSON", std::to_string(text.size()) + " bytes of JSON is over the " +
                               std::to_string(options.max_json_bytes) +
                               "-byte limit (store buffers in a .bin file or a GLB)");
        return std::nullopt;
    }
    if (text.starts_with("\xEF\xBB\xBF")) {
        diag.error("JSON", "starts with a UTF-8 byte order mark, which glTF forbids");
        return std::nullopt;
    }
    int depth = 0;
    std::uint64_t values = 1;
    bool in_string = false;
    bool escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped) {
                escaped = false;
            } else if (c == '\\') {
                escaped = true;
            } else if (c == '"') {
                in_string = false;
            }
            continue;
        }
        switch (c) {
        case '"':
            in_string = true;
            break;
        case '{':
        case '[':
            if (++depth > options.max_json_depth) {
                diag.error("JSON", "nested deeper than " + std::to_string(options.max_json_depth) +
                                       " levels at byte " + std::to_string(i));
                return std::nullopt;
            }
            ++values;
            break;
        case '}':
        case ']':
            --depth;
            break;
        case ',':
        case ':':
            ++values;
            break;
        default:
            break;
        }
        if (values > options.max_json_values) {
            diag.error("JSON",
                       "more than " + std::to_string(options.max_json_values) + " values (limit)");
            return std::nullopt;
        }
    }
    return values;
}

std::optional<JsonPrepass> prepass_json(std::string_view text, std::uint64_t json_values, bool glb,
                                        std::optional<std::uint64_t> bin_bytes,
                                        const FolderJail& jail, const LoadOptions& options,
                                        Diagnostics& diag) {
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::exception& e) {
        diag.error("JSON", std::string("invalid JSON: ") + e.what());
        return std::nullopt;
    }
    if (!doc.is_object()) {
        diag.error("JSON", "the top level is not an object");
        return std::nullopt;
    }
    const std::uint64_t estimate = estimate_parse_bytes(doc, json_values);
    if (estimate > PARSE_BUDGET_BYTES) {
        diag.error("JSON", "declares too many objects (about " + std::to_string(estimate >> 20) +
                               " MiB once parsed; limit " +
                               std::to_string(PARSE_BUDGET_BYTES >> 20) + " MiB)");
        return std::nullopt;
    }
    JsonPrepass out;
    if (!check_asset(doc, diag)) {
        return std::nullopt;
    }
    check_extensions(doc, out, diag);
    bool changed = false;
    check_buffers(doc, glb, bin_bytes, jail, options, changed, diag);
    check_images(doc, jail, out, changed, diag);
    if (diag.failed()) {
        return std::nullopt;
    }
    find_base_color_images(doc, out);
    if (sanitize(doc, out) || changed) {
        out.rewritten = doc.dump();
    }
    return out;
}

} // namespace ink::assets::detail
