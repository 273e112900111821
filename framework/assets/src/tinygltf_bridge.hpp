#pragma once
// The one place that calls into tinygltf: our file-system callbacks (every path resolved
// inside the model's folder, nothing expanded, nothing written), a no-op image loader (tinygltf
// never decodes), and every call wrapped so no exception escapes.

#include "diagnostics.hpp"
#include "safe_fs.hpp"

#include <ink/assets/image_decoder.hpp>
#include <ink/assets/load_options.hpp>

#include <tiny_gltf.h>

#include <map>
#include <optional>
#include <set>
#include <span>
#include <string_view>
#include <vector>

namespace ink::assets::detail {

/// What tinygltf produced.
struct ParsedGltf {
    tinygltf::Model model;
    /// Encoded bytes of the images given by URI (file or data:) that a material uses as base
    /// colour, by image index; images in a bufferView are sliced from their buffer by us after
    /// range checks, other URI images are only probed.
    std::map<int, std::vector<unsigned char>> uri_images;
    /// Header of every URI image tinygltf read (nullopt: not PNG or JPEG, or garbled).
    std::map<int, std::optional<ImageInfo>> uri_image_headers;
};

/// Parses a .gltf's JSON text; `keep` lists the images whose bytes to keep.
std::optional<ParsedGltf> parse_gltf_json(std::string_view json, const FolderJail& jail,
                                          const LoadOptions& options, Diagnostics& diag,
                                          const std::set<int>& keep = {});

/// Parses a GLB stream in the layout tinygltf reads (see build_glb()).
std::optional<ParsedGltf> parse_glb_stream(std::span<const unsigned char> glb,
                                           const FolderJail& jail, const LoadOptions& options,
                                           Diagnostics& diag, const std::set<int>& keep = {});

} // namespace ink::assets::detail
