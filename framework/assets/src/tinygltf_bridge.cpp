#include "tinygltf_bridge.hpp"

#include <exception>
#include <new>
#include <span>
#include <string>

namespace ink::assets::detail {
namespace {

struct CallbackContext {
    const FolderJail* jail = nullptr;
    const LoadOptions* options = nullptr;
    ParsedGltf* parsed = nullptr;
    const std::set<int>* keep = nullptr;
};

bool file_exists(const std::string& path, void* user) {
    const auto* ctx = static_cast<CallbackContext*>(user);
    return ctx->jail->resolve_joined(path).ok();
}

// Never expands anything: no ~, no $VAR, no shell (CVE-2022-3008 was wordexp here).
std::string expand_file_path(const std::string& path, void*) {
    return path;
}

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void* user) {
    const auto* ctx = static_cast<CallbackContext*>(user);
    Result<std::filesystem::path> resolved = ctx->jail->resolve_joined(path);
    if (!resolved) {
        if (err) {
            *err += resolved.error().message;
        }
        return false;
    }
    Result<std::vector<unsigned char>> bytes =
        read_regular_file(*resolved, ctx->options->max_file_bytes, ctx->options->on_open);
    if (!bytes) {
        if (err) {
            *err += bytes.error().message;
        }
        return false;
    }
    *out = std::move(*bytes);
    return true;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
    if (err) {
        *err += "writing is disabled";
    }
    return false;
}

// tinygltf hands image bytes here. For an image in a bufferView the pointer is computed
// without a range check and may lie past the buffer: never touch it. For a URI image the bytes
// are a vector tinygltf owns, exactly `size` long: probe its header, and keep a copy of the
// images a material will decode.
bool keep_image_bytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void* user) {
    auto* ctx = static_cast<CallbackContext*>(user);
    if (image == nullptr || image->bufferView >= 0 || bytes == nullptr || size <= 0) {
        return true;
    }
    const auto encoded = std::as_bytes(std::span(bytes, static_cast<std::size_t>(size)));
    Result<ImageInfo> header = probe_image(encoded);
    ctx->parsed->uri_image_headers[index] =
        header ? std::optional<ImageInfo>(*header) : std::nullopt;
    if (ctx->keep->contains(index)) {
        ctx->parsed->uri_images[index].assign(bytes, bytes + size);
    }
    return true;
}

void report(const std::string& text, bool as_error, Diagnostics& diag) {
    std::size_t begin = 0;
    while (begin < text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string::npos) {
            end = text.size();
        }
        std::string line = text.substr(begin, end - begin);
        while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) {
            line.pop_back();
        }
        if (line.size() > 300) {
            line = line.substr(0, 300) + "..."; // tinygltf quotes whole data: URIs
        }
        if (!line.empty()) {
            if (as_error) {
                diag.error("tinygltf", line);
            } else {
                diag.warn("tinygltf", line);
            }
        }
        begin = end + 1;
    }
}

template <class Parse>
std::optional<ParsedGltf> run(const FolderJail& jail, const LoadOptions& options, Diagnostics& diag,
                              const std::set<int>& keep, Parse&& parse) {
    ParsedGltf parsed;
    CallbackContext ctx{&jail, &options, &parsed, &keep};
    std::string err;
    std::string warn;
    bool ok = false;
    try {
        tinygltf::TinyGLTF loader;
        loader.SetFsCallbacks(tinygltf::FsCallbacks{&file_exists, &expand_file_path,
                                                    &read_whole_file, &write_whole_file, &ctx});
        loader.SetImageLoader(&keep_image_bytes, &ctx);
        ok = parse(loader, parsed.model, err, warn);
    } catch (const std::bad_alloc&) {
        diag.error("tinygltf", "ran out of memory while parsing (std::bad_alloc)");
        return std::nullopt;
    } catch (const std::exception& e) {
        diag.error("tinygltf", std::string("threw: ") + e.what());
        return std::nullopt;
    } catch (...) {
        diag.error("tinygltf", "threw an unknown exception");
        return std::nullopt;
    }
    report(warn, false, diag);
    if (!ok) {
        report(err.empty() ? std::string("failed without a message") : err, true, diag);
        return std::nullopt;
    }
    report(err, false, diag); // tinygltf sometimes records errors and carries on
    return parsed;
}

} // namespace

std::optional<ParsedGltf> parse_gltf_json(std::string_view json, const FolderJail& jail,
                                          const LoadOptions& options, Diagnostics& diag,
                                          const std::set<int>& keep) {
    return run(jail, options, diag, keep,
               [&](tinygltf::TinyGLTF& loader, tinygltf::Model& model, std::string& err,
                   std::string& warn) {
                   return loader.LoadASCIIFromString(&model, &err, &warn, json.data(),
                                                     static_cast<unsigned int>(json.size()),
                                                     jail.root(), tinygltf::NO_REQUIRE);
               });
}

std::optional<ParsedGltf> parse_glb_stream(std::span<const unsigned char> glb,
                                           const FolderJail& jail, const LoadOptions& options,
                                           Diagnostics& diag, const std::set<int>& keep) {
    return run(jail, options, diag, keep,
               [&](tinygltf::TinyGLTF& loader, tinygltf::Model& model, std::string& err,
                   std::string& warn) {
                   return loader.LoadBinaryFromMemory(&model, &err, &warn, glb.data(),
                                                      static_cast<unsigned int>(glb.size()),
                                                      jail.root(), tinygltf::NO_REQUIRE);
               });
}

} // namespace ink::assets::detail
