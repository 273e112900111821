#include "builders.hpp"
#include "diagnostics.hpp"
#include "glb.hpp"
#include "json_prepass.hpp"
#include "safe_fs.hpp"
#include "tinygltf_bridge.hpp"
#include "validate.hpp"

#include <ink/assets/gltf_loader.hpp>
#include <ink/core/log.hpp>

#include <algorithm>
#include <system_error>

namespace ink::assets {

Result<Model> load_gltf(const std::filesystem::path& path, const LoadOptions& requested) {
    using namespace detail;
    // Whatever the caller asks for, no file or buffer over 1 GiB (issue 4).
    constexpr std::uint64_t HARD_LIMIT = 1ull << 30;
    LoadOptions options = requested;
    options.max_file_bytes = std::min(options.max_file_bytes, HARD_LIMIT);
    options.max_buffer_bytes = std::min(options.max_buffer_bytes, HARD_LIMIT);
    const std::string file = path.string();
    std::error_code ec;
    // The top file is the user's choice and may be a symlink; its target's folder is the jail.
    const std::filesystem::path canonical = std::filesystem::canonical(path, ec);
    if (ec) {
        return ink::error(ec == std::errc::no_such_file_or_directory ? ErrorKind::NotFound
                                                                     : ErrorKind::Io,
                          file + ": " + ec.message());
    }
    Result<FolderJail> jail = FolderJail::create(canonical.parent_path());
    if (!jail) {
        return ink::error(jail.error().kind, file + ": " + jail.error().message);
    }
    Result<std::vector<unsigned char>> bytes =
        read_regular_file(canonical, options.max_file_bytes, options.on_open);
    if (!bytes) {
        return ink::error(bytes.error().kind, file + ": " + bytes.error().message);
    }

    Diagnostics diag(file);
    std::optional<GlbChunks> glb;
    std::string_view json(reinterpret_cast<const char*>(bytes->data()), bytes->size());
    if (is_glb(*bytes) || path.extension() == ".glb") {
        glb = parse_glb(*bytes, diag);
        if (!glb) {
            return diag.to_error();
        }
        json = glb->json;
    }
    const std::optional<std::uint64_t> values = scan_json(json, options, diag);
    if (!values) {
        return diag.to_error();
    }
    std::optional<std::uint64_t> bin_bytes;
    if (glb && glb->bin) {
        bin_bytes = glb->bin->size();
    }
    std::optional<JsonPrepass> prepass =
        prepass_json(json, *values, glb.has_value(), bin_bytes, *jail, options, diag);
    if (!prepass) {
        return diag.to_error();
    }

    std::optional<ParsedGltf> parsed;
    const std::string_view tinygltf_json = prepass->rewritten.empty() ? json : prepass->rewritten;
    if (!glb) {
        parsed = parse_gltf_json(tinygltf_json, *jail, options, diag, prepass->base_color_images);
    } else if (prepass->rewritten.empty() && glb->canonical) {
        parsed = parse_glb_stream(glb->stream, *jail, options, diag, prepass->base_color_images);
    } else {
        const std::vector<unsigned char> rebuilt = build_glb(tinygltf_json, glb->bin);
        parsed = parse_glb_stream(rebuilt, *jail, options, diag, prepass->base_color_images);
    }
    // Freed, not just cleared: tinygltf copied what it keeps.
    std::string().swap(prepass->rewritten);
    std::vector<unsigned char>().swap(*bytes);
    if (!parsed) {
        return diag.to_error();
    }

    validate_buffers(parsed->model, *prepass, options, diag);
    if (!diag.failed()) {
        validate_meshes(parsed->model, *prepass, diag);
        validate_materials(parsed->model, diag);
        validate_nodes(parsed->model, options, diag);
    }
    if (diag.failed()) {
        return diag.to_error();
    }

    Model model;
    build_materials(*parsed, *prepass, options, diag, model);
    if (diag.failed()) {
        return diag.to_error();
    }
    BuiltMeshes meshes = build_meshes(parsed->model, *prepass, options, diag);
    if (diag.failed()) {
        return diag.to_error();
    }
    parsed->model.buffers.clear(); // the bytes now live in meshes and images
    parsed->uri_images.clear();
    build_nodes(parsed->model, std::move(meshes), diag, model);
    if (diag.failed()) {
        return diag.to_error();
    }
    model.warnings = diag.take_warnings();
    for (const std::string& warning : model.warnings) {
        log::warn("assets", "{}", warning);
    }
    return model;
}

} // namespace ink::assets
