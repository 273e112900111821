#include "builders.hpp"
#include "validate.hpp"

#include <ink/assets/image_decoder.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <string>

namespace ink::assets::detail {
namespace {

using scene::SamplerData;

// The encoded bytes of image `index`: its bufferView slice or the copy tinygltf gave us.
std::optional<std::span<const std::byte>> image_bytes(const ParsedGltf& parsed, int index) {
    const tinygltf::Model& model = parsed.model;
    const tinygltf::Image& image = model.images[static_cast<std::size_t>(index)];
    if (image.bufferView >= 0) {
        // validate_buffers and validate_materials proved this view lies inside its buffer.
        const auto& view = model.bufferViews[static_cast<std::size_t>(image.bufferView)];
        const auto& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
        return std::as_bytes(std::span(data).subspan(view.byteOffset, view.byteLength));
    }
    auto it = parsed.uri_images.find(index);
    if (it == parsed.uri_images.end()) {
        return std::nullopt;
    }
    return std::as_bytes(std::span(it->second));
}

std::string image_name(const tinygltf::Image& image, int index) {
    if (!image.name.empty()) {
        return image.name;
    }
    return image.uri.empty() ? "image " + std::to_string(index) : image.uri;
}

SamplerData::Wrap wrap_mode(int mode, const std::string& path, Diagnostics& diag) {
    switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT:
        return SamplerData::Wrap::Repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return SamplerData::Wrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return SamplerData::Wrap::MirroredRepeat;
    default:
        diag.warn(path, "unknown wrap mode " + std::to_string(mode) + "; REPEAT used");
        return SamplerData::Wrap::Repeat;
    }
}

SamplerData sampler_data(const tinygltf::Model& model, int index, Diagnostics& diag) {
    SamplerData out;
    if (index < 0) {
        return out;
    }
    const tinygltf::Sampler& s = model.samplers[static_cast<std::size_t>(index)];
    const std::string path = json_path("samplers", static_cast<std::size_t>(index));
    out.wrap_u = wrap_mode(s.wrapS, path + "/wrapS", diag);
    out.wrap_v = wrap_mode(s.wrapT, path + "/wrapT", diag);
    out.mag = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? SamplerData::Filter::Nearest
                                                             : SamplerData::Filter::Linear;
    switch (s.minFilter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
        out.min = SamplerData::Filter::Nearest;
        out.mipmaps = false;
        break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
        out.mipmaps = false;
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        out.min = SamplerData::Filter::Nearest;
        break;
    default: // LINEAR_MIPMAP_*, or unset
        break;
    }
    return out;
}

bool finite_all(const std::vector<double>& v, std::size_t size) {
    return v.size() == size && all_finite(v);
}

const tinygltf::Value* extension(const tinygltf::ExtensionMap& map, const char* name) {
    auto it = map.find(name);
    return it == map.end() || !it->second.IsObject() ? nullptr : &it->second;
}

double number_or(const tinygltf::Value& object, const char* key, double fallback) {
    if (!object.Has(key) || !object.Get(key).IsNumber()) {
        return fallback;
    }
    const double v = object.Get(key).GetNumberAsDouble();
    return finite_float(v) ? v : fallback;
}

glm::vec2 vec2_or(const tinygltf::Value& object, const char* key, glm::vec2 fallback) {
    if (!object.Has(key) || !object.Get(key).IsArray() || object.Get(key).ArrayLen() != 2) {
        return fallback;
    }
    const tinygltf::Value& a = object.Get(key);
    if (!a.Get(0).IsNumber() || !a.Get(1).IsNumber()) {
        return fallback;
    }
    const double x = a.Get(0).GetNumberAsDouble();
    const double y = a.Get(1).GetNumberAsDouble();
    return finite_float(x) && finite_float(y) ? glm::vec2(x, y) : fallback;
}

// Decodes images on first use; remembers failures so each warns once.
class ImageCache {
  public:
    ImageCache(const ParsedGltf& parsed, const JsonPrepass& prepass, const LoadOptions& options,
               Diagnostics& diag, Model& out)
        : m_parsed(parsed), m_prepass(prepass), m_options(options), m_diag(diag), m_out(out) {}

    // Model::images index for glTF image `index`, or -1 when it cannot be used.
    std::int32_t get(int index) {
        if (auto it = m_done.find(index); it != m_done.end()) {
            return it->second;
        }
        return m_done[index] = decode(index);
    }

  private:
    std::int32_t decode(int index) {
        const std::string path = json_path("images", static_cast<std::size_t>(index));
        std::optional<std::span<const std::byte>> bytes = image_bytes(m_parsed, index);
        if (!bytes) {
            if (!m_prepass.missing_images.contains(index)) {
                m_diag.warn(path, "image data could not be read; texture dropped");
            }
            return -1;
        }
        if (!m_options.decode_images) {
            return -1;
        }
        const tinygltf::Image& image = m_parsed.model.images[static_cast<std::size_t>(index)];
        Result<scene::ImageData> decoded =
            decode_image(*bytes, image_name(image, index), m_options);
        if (!decoded) {
            m_diag.warn(path, decoded.error().message + "; texture dropped");
            return -1;
        }
        m_out.images.push_back(std::move(*decoded));
        return static_cast<std::int32_t>(m_out.images.size() - 1);
    }

    const ParsedGltf& m_parsed;
    const JsonPrepass& m_prepass;
    const LoadOptions& m_options;
    Diagnostics& m_diag;
    Model& m_out;
    std::map<int, std::int32_t> m_done;
};

// Header checks for every image, used or not: one over the limits is an attack on whoever
// opens the file next, so it refuses the whole file.
void check_all_image_headers(const ParsedGltf& parsed, const LoadOptions& options,
                             Diagnostics& diag) {
    for (std::size_t i = 0; i < parsed.model.images.size(); ++i) {
        std::optional<ImageInfo> info;
        if (parsed.model.images[i].bufferView >= 0) {
            if (Result<ImageInfo> probed = probe_image(*image_bytes(parsed, static_cast<int>(i)))) {
                info = *probed;
            }
        } else if (auto it = parsed.uri_image_headers.find(static_cast<int>(i));
                   it != parsed.uri_image_headers.end()) {
            info = it->second;
        }
        if (!info) {
            continue; // missing, not PNG/JPEG or garbled: dropped with a warning if used
        }
        if (Result<void> ok = check_image_limits(*info, options, "image"); !ok) {
            diag.error(json_path("images", i), ok.error().message);
        }
    }
}

void apply_texture(const tinygltf::Model& model, const tinygltf::TextureInfo& info,
                   const std::string& path, ImageCache& images, Diagnostics& diag,
                   scene::MaterialData& out) {
    if (info.index < 0) {
        return;
    }
    const tinygltf::Texture& texture = model.textures[static_cast<std::size_t>(info.index)];
    if (texture.source < 0) {
        diag.warn(path, "texture has no PNG or JPEG source; dropped");
        return;
    }
    out.base_color_image = images.get(texture.source);
    out.sampler = sampler_data(model, texture.sampler, diag);
    int tex_coord = info.texCoord;
    if (const tinygltf::Value* t = extension(info.extensions, "KHR_texture_transform")) {
        out.uv_offset = vec2_or(*t, "offset", glm::vec2(0.0f));
        out.uv_scale = vec2_or(*t, "scale", glm::vec2(1.0f));
        out.uv_rotation = static_cast<float>(number_or(*t, "rotation", 0.0));
        tex_coord = static_cast<int>(number_or(*t, "texCoord", tex_coord));
    }
    if (tex_coord != 0) {
        diag.warn(path + "/texCoord",
                  "uses TEXCOORD_" + std::to_string(tex_coord) + "; Inkwell reads TEXCOORD_0");
    }
}

} // namespace

void build_materials(const ParsedGltf& parsed, const JsonPrepass& prepass,
                     const LoadOptions& options, Diagnostics& diag, Model& out) {
    const tinygltf::Model& model = parsed.model;
    check_all_image_headers(parsed, options, diag);
    if (diag.failed()) {
        return;
    }
    ImageCache images(parsed, prepass, options, diag, out);
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& m = model.materials[i];
        const std::string path = json_path("materials", i);
        scene::MaterialData mat;
        mat.name = m.name.empty() ? "material " + std::to_string(i) : m.name;
        const auto& pbr = m.pbrMetallicRoughness;
        if (finite_all(pbr.baseColorFactor, 4)) {
            mat.base_color = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                       pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
        } else if (!pbr.baseColorFactor.empty()) {
            diag.warn(path + "/pbrMetallicRoughness/baseColorFactor", "invalid; white used");
        }
        apply_texture(model, pbr.baseColorTexture, path + "/pbrMetallicRoughness/baseColorTexture",
                      images, diag, mat);
        if (const tinygltf::Value* sg =
                extension(m.extensions, "KHR_materials_pbrSpecularGlossiness");
            sg != nullptr && pbr.baseColorTexture.index < 0) {
            // Old exporters: the diffuse colour stands in for the base colour.
            if (sg->Has("diffuseFactor") && sg->Get("diffuseFactor").IsArray() &&
                sg->Get("diffuseFactor").ArrayLen() == 4) {
                const tinygltf::Value& f = sg->Get("diffuseFactor");
                for (int c = 0; c < 4; ++c) {
                    const double v = f.Get(c).IsNumber() ? f.Get(c).GetNumberAsDouble() : 1.0;
                    mat.base_color[c] = finite_float(v) ? static_cast<float>(v) : 1.0f;
                }
            }
            if (sg->Has("diffuseTexture") && sg->Get("diffuseTexture").IsObject()) {
                const tinygltf::Value& t = sg->Get("diffuseTexture");
                const int index = static_cast<int>(number_or(t, "index", -1));
                if (valid_index(index, model.textures.size())) {
                    tinygltf::TextureInfo info;
                    info.index = index;
                    info.texCoord = static_cast<int>(number_or(t, "texCoord", 0));
                    apply_texture(model, info, path + "/extensions/diffuseTexture", images, diag,
                                  mat);
                }
            }
        }
        if (finite_all(m.emissiveFactor, 3)) {
            mat.emissive = glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
        }
        if (m.emissiveTexture.index >= 0 && mat.emissive != glm::vec3(0.0f)) {
            // glTF emission is factor x texture. Without emissive textures, the factor alone
            // (often 1, 1, 1) would paint the whole object white: drop the emission instead.
            diag.warn(path + "/emissiveTexture",
                      "emissive textures are not supported; emission ignored");
            mat.emissive = glm::vec3(0.0f);
        }
        if (const tinygltf::Value* e = extension(m.extensions, "KHR_materials_emissive_strength")) {
            // Capped so the product stays finite in float.
            mat.emissive *=
                static_cast<float>(std::clamp(number_or(*e, "emissiveStrength", 1.0), 0.0, 1.0e6));
        }
        if (m.alphaMode == "MASK") {
            mat.alpha_mode = scene::AlphaMode::Mask;
        } else if (m.alphaMode == "BLEND") {
            mat.alpha_mode = scene::AlphaMode::Blend;
        } else if (m.alphaMode != "OPAQUE") {
            diag.warn(path + "/alphaMode", "unknown \"" + m.alphaMode + "\"; OPAQUE used");
        }
        mat.alpha_cutoff = finite_float(m.alphaCutoff) && m.alphaCutoff >= 0.0
                               ? static_cast<float>(m.alphaCutoff)
                               : 0.5f;
        mat.double_sided = m.doubleSided;
        mat.unlit = extension(m.extensions, "KHR_materials_unlit") != nullptr;
        out.materials.push_back(std::move(mat));
    }
    for (const std::string& name : prepass.extensions_used) {
        if (!is_supported_extension(name)) {
            diag.warn("/extensionsUsed", name + " is ignored");
        }
    }
}

} // namespace ink::assets::detail
