#pragma once
// Limits that keep an untrusted glTF file from exhausting memory, the stack or the disk cache.
// Every limit a file breaks is an ErrorKind::InvalidInput error naming the limit.

#include <cstdint>
#include <filesystem>
#include <functional>

namespace ink::assets {

/// Resource limits and hooks for load_gltf() and decode_image().
struct LoadOptions {
    /// The .gltf/.glb file and every external file it names (buffers, images).
    std::uint64_t max_file_bytes = 256ull << 20;
    /// Each buffer's byteLength (the hard ceiling is 1 GiB).
    std::uint64_t max_buffer_bytes = 512ull << 20;
    /// Widest or tallest image decoded.
    std::uint32_t max_image_side = 16384;
    /// Decoded RGBA8 bytes of one image.
    std::uint64_t max_image_bytes = 256ull << 20;
    /// Vertex and index bytes of all meshes the model produces (44 bytes a vertex, 4 an index).
    std::uint64_t max_mesh_bytes = 512ull << 20;
    /// The JSON text (a .gltf file, or a GLB's JSON chunk). Two JSON trees and tinygltf's copy of
    /// embedded data: URIs exist at once, so this bounds peak memory more than the file limit.
    std::uint64_t max_json_bytes = 64ull << 20;
    /// Nesting of JSON arrays and objects; checked before any JSON parser runs.
    int max_json_depth = 256;
    /// JSON values (counted as brackets, commas and colons before parsing); bounds the memory
    /// tinygltf's and our own JSON trees take.
    std::uint64_t max_json_values = 1u << 20;
    /// Length of the longest parent chain in the node hierarchy.
    int max_node_depth = 256;
    /// False: images are range-checked and probed but not decoded (geometry-only tools).
    bool decode_images = true;
    /// Called with the resolved path of every file the loader opens, just before it is opened
    /// (tests audit it; tools may log it).
    std::function<void(const std::filesystem::path&)> on_open;
};

} // namespace ink::assets
