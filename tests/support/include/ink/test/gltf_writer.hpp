#pragma once
// Test helpers: temporary folders and small glTF / GLB / PNG files written on the fly, so the
// loader's tests need no checked-in data and each hole is proven with a file made for it.

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace ink::assets::fixtures {

namespace fs = std::filesystem;

/// A fresh folder under the system temp folder, removed (with its contents) on destruction.
class TempDir {
  public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    /// The folder.
    [[nodiscard]] const fs::path& path() const { return m_path; }
    /// A path inside the folder.
    [[nodiscard]] fs::path operator/(const std::string& name) const { return m_path / name; }

  private:
    fs::path m_path;
};

/// Writes bytes to a file (creating parent folders).
void write_file(const fs::path& path, std::span<const std::uint8_t> bytes);
/// Writes text to a file (creating parent folders).
void write_text(const fs::path& path, const std::string& text);

/// glTF component types.
inline constexpr int BYTE = 5120;
inline constexpr int UBYTE = 5121;
inline constexpr int SHORT = 5122;
inline constexpr int USHORT = 5123;
inline constexpr int UINT = 5125;
inline constexpr int FLOAT = 5126;

/// Builds a glTF document with one binary buffer; `doc` is public for tests to poke at.
class GltfWriter {
  public:
    GltfWriter();

    /// Appends bytes (4-aligned) as a bufferView; returns its index.
    int view(std::span<const std::uint8_t> bytes, int stride = 0);
    /// An accessor on a view; returns its index.
    int accessor(int view, int component_type, std::size_t count, const std::string& type,
                 std::size_t offset = 0, bool normalized = false);
    /// VEC3 FLOAT positions with min/max.
    int positions(const std::vector<glm::vec3>& values);
    /// VEC3 FLOAT normals.
    int normals(const std::vector<glm::vec3>& values);
    /// VEC2 FLOAT texture coordinates.
    int uvs(const std::vector<glm::vec2>& values);
    /// SCALAR indices of `component_type` (UBYTE, USHORT or UINT).
    int indices(const std::vector<std::uint32_t>& values, int component_type = UINT);
    /// A mesh with one primitive; returns its index.
    int mesh(const nlohmann::json& primitive);
    /// A node; returns its index.
    int node(const nlohmann::json& node);
    /// Sets the one scene's root nodes.
    void scene(const std::vector<int>& roots);
    /// An image in a bufferView; returns its index.
    int image(std::span<const std::uint8_t> encoded, const std::string& mime = "image/png");
    /// A material with a base colour texture of `image` (and a sampler); returns its index.
    int textured_material(int image);

    /// Writes `name`.gltf into `dir` with the buffer beside it as `bin_name`, or embedded as a
    /// data: URI when `bin_name` is empty. Returns the .gltf path.
    fs::path write_gltf(const fs::path& dir, const std::string& name,
                        const std::string& bin_name = "") const;
    /// Writes `name`.glb into `dir` (buffer 0 in the BIN chunk). Returns its path.
    fs::path write_glb(const fs::path& dir, const std::string& name) const;

    nlohmann::json doc;
    std::vector<std::uint8_t> bin;
};

/// A GLB file from a JSON text and optional BIN chunk bytes.
std::vector<std::uint8_t> make_glb(const std::string& json, std::span<const std::uint8_t> bin);

/// A PNG of `width` x `height` RGBA8 pixels, all `rgba`, deflated at `level`. Rows are streamed
/// through zlib, so a huge all-zero image is small (a decompression bomb).
std::vector<std::uint8_t> make_png(std::uint32_t width, std::uint32_t height,
                                   std::array<std::uint8_t, 4> rgba = {255, 0, 0, 255},
                                   int level = 6);

/// About 1 MB of PNG that decodes to 16384 x 16384 RGBA (1 GiB); made once per process.
const std::vector<std::uint8_t>& png_bomb();

/// A cube of 24 vertices (4 per face, split at the edges) and 12 triangles, no normals.
struct Cube {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};
/// The unit cube centred on the origin, counter-clockwise faces seen from outside.
Cube split_cube();

} // namespace ink::assets::fixtures
