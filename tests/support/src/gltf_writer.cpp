#include <ink/test/gltf_writer.hpp>

#include <array>
#include <atomic>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <zlib.h>

namespace ink::assets::fixtures {
namespace {

void put_u32_le(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
}

void put_u32_be(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int i = 3; i >= 0; --i) {
        out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
}

void png_chunk(std::vector<std::uint8_t>& out, const char* type,
               std::span<const std::uint8_t> data) {
    put_u32_be(out, static_cast<std::uint32_t>(data.size()));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    const uLong crc = crc32(0L, out.data() + start, static_cast<uInt>(out.size() - start));
    put_u32_be(out, static_cast<std::uint32_t>(crc));
}

template <class T>
std::span<const std::uint8_t> bytes_of(const std::vector<T>& v) {
    return {reinterpret_cast<const std::uint8_t*>(v.data()), v.size() * sizeof(T)};
}

std::string base64(std::span<const std::uint8_t> in) {
    static const char* ALPHABET =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const std::uint32_t v =
            std::uint32_t{in[i]} << 16 | std::uint32_t{in[i + 1]} << 8 | in[i + 2];
        for (int s = 18; s >= 0; s -= 6) {
            out += ALPHABET[(v >> s) & 63];
        }
    }
    if (i + 1 == in.size()) {
        const std::uint32_t v = std::uint32_t{in[i]} << 16;
        out += ALPHABET[(v >> 18) & 63];
        out += ALPHABET[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == in.size()) {
        const std::uint32_t v = std::uint32_t{in[i]} << 16 | std::uint32_t{in[i + 1]} << 8;
        out += ALPHABET[(v >> 18) & 63];
        out += ALPHABET[(v >> 12) & 63];
        out += ALPHABET[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

} // namespace

TempDir::TempDir() {
    static std::atomic<int> counter{0};
    std::random_device rd;
    m_path = fs::temp_directory_path() /
             ("inkwell-assets-" + std::to_string(rd()) + "-" + std::to_string(counter++));
    fs::create_directories(m_path);
}

TempDir::~TempDir() {
    std::error_code ec;
    fs::remove_all(m_path, ec);
}

void write_file(const fs::path& path, std::span<const std::uint8_t> bytes) {
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) {
        throw std::runtime_error("cannot write " + path.string());
    }
}

void write_text(const fs::path& path, const std::string& text) {
    write_file(path, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

GltfWriter::GltfWriter() {
    doc = {{"asset", {{"version", "2.0"}}}};
}

int GltfWriter::view(std::span<const std::uint8_t> bytes, int stride) {
    while (bin.size() % 4 != 0) {
        bin.push_back(0);
    }
    nlohmann::json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes.size()}};
    if (stride != 0) {
        v["byteStride"] = stride;
    }
    bin.insert(bin.end(), bytes.begin(), bytes.end());
    doc["bufferViews"].push_back(v);
    return static_cast<int>(doc["bufferViews"].size() - 1);
}

int GltfWriter::accessor(int view_index, int component_type, std::size_t count,
                         const std::string& type, std::size_t offset, bool normalized) {
    nlohmann::json a = {{"componentType", component_type}, {"count", count}, {"type", type}};
    if (view_index >= 0) {
        a["bufferView"] = view_index;
    }
    if (offset != 0) {
        a["byteOffset"] = offset;
    }
    if (normalized) {
        a["normalized"] = true;
    }
    doc["accessors"].push_back(a);
    return static_cast<int>(doc["accessors"].size() - 1);
}

int GltfWriter::positions(const std::vector<glm::vec3>& values) {
    const int a = accessor(view(bytes_of(values)), FLOAT, values.size(), "VEC3");
    glm::vec3 lo = values.empty() ? glm::vec3(0.0f) : values[0];
    glm::vec3 hi = lo;
    for (const glm::vec3& v : values) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    doc["accessors"][static_cast<std::size_t>(a)]["min"] = {lo.x, lo.y, lo.z};
    doc["accessors"][static_cast<std::size_t>(a)]["max"] = {hi.x, hi.y, hi.z};
    return a;
}

int GltfWriter::normals(const std::vector<glm::vec3>& values) {
    return accessor(view(bytes_of(values)), FLOAT, values.size(), "VEC3");
}

int GltfWriter::uvs(const std::vector<glm::vec2>& values) {
    return accessor(view(bytes_of(values)), FLOAT, values.size(), "VEC2");
}

int GltfWriter::indices(const std::vector<std::uint32_t>& values, int component_type) {
    std::vector<std::uint8_t> raw;
    for (std::uint32_t v : values) {
        const int size = component_type == UBYTE ? 1 : component_type == USHORT ? 2 : 4;
        for (int i = 0; i < size; ++i) {
            raw.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
        }
    }
    return accessor(view(raw), component_type, values.size(), "SCALAR");
}

int GltfWriter::mesh(const nlohmann::json& primitive) {
    doc["meshes"].push_back({{"primitives", {primitive}}});
    return static_cast<int>(doc["meshes"].size() - 1);
}

int GltfWriter::node(const nlohmann::json& n) {
    doc["nodes"].push_back(n);
    return static_cast<int>(doc["nodes"].size() - 1);
}

void GltfWriter::scene(const std::vector<int>& roots) {
    doc["scenes"] = nlohmann::json::array({{{"nodes", roots}}});
    doc["scene"] = 0;
}

int GltfWriter::image(std::span<const std::uint8_t> encoded, const std::string& mime) {
    doc["images"].push_back({{"bufferView", view(encoded)}, {"mimeType", mime}});
    return static_cast<int>(doc["images"].size() - 1);
}

int GltfWriter::textured_material(int image_index) {
    if (!doc.contains("samplers")) {
        doc["samplers"].push_back({{"magFilter", 9728}, {"minFilter", 9986}, {"wrapS", 33071}});
    }
    doc["textures"].push_back({{"source", image_index}, {"sampler", 0}});
    const auto texture = doc["textures"].size() - 1;
    doc["materials"].push_back(
        {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", texture}}}}}});
    return static_cast<int>(doc["materials"].size() - 1);
}

fs::path GltfWriter::write_gltf(const fs::path& dir, const std::string& name,
                                const std::string& bin_name) const {
    nlohmann::json out = doc;
    if (!bin.empty()) {
        const std::string uri =
            bin_name.empty() ? "data:application/octet-stream;base64," + base64(bin) : bin_name;
        out["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}, {"uri", uri}}});
        if (!bin_name.empty()) {
            write_file(dir / bin_name, bin);
        }
    }
    const fs::path path = dir / (name + ".gltf");
    write_text(path, out.dump(1));
    return path;
}

fs::path GltfWriter::write_glb(const fs::path& dir, const std::string& name) const {
    nlohmann::json out = doc;
    if (!bin.empty()) {
        out["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}}});
    }
    const fs::path path = dir / (name + ".glb");
    write_file(path, make_glb(out.dump(), bin));
    return path;
}

std::vector<std::uint8_t> make_glb(const std::string& json, std::span<const std::uint8_t> bin) {
    const std::size_t json_padded = (json.size() + 3) / 4 * 4;
    const std::size_t bin_padded = (bin.size() + 3) / 4 * 4;
    std::vector<std::uint8_t> out;
    put_u32_le(out, 0x46546C67);
    put_u32_le(out, 2);
    put_u32_le(
        out, static_cast<std::uint32_t>(12 + 8 + json_padded + (bin.empty() ? 0 : 8 + bin_padded)));
    put_u32_le(out, static_cast<std::uint32_t>(json_padded));
    put_u32_le(out, 0x4E4F534A);
    out.insert(out.end(), json.begin(), json.end());
    out.resize(out.size() + json_padded - json.size(), ' ');
    if (!bin.empty()) {
        put_u32_le(out, static_cast<std::uint32_t>(bin_padded));
        put_u32_le(out, 0x004E4942);
        out.insert(out.end(), bin.begin(), bin.end());
        out.resize(out.size() + bin_padded - bin.size(), 0);
    }
    return out;
}

std::vector<std::uint8_t> make_png(std::uint32_t width, std::uint32_t height,
                                   std::array<std::uint8_t, 4> rgba, int level) {
    std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> ihdr;
    put_u32_be(ihdr, width);
    put_u32_be(ihdr, height);
    ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0}); // 8-bit RGBA, deflate, no filter, no interlace
    png_chunk(out, "IHDR", ihdr);

    std::vector<std::uint8_t> row(1 + std::size_t{width} * 4, 0); // filter byte 0, then pixels
    for (std::uint32_t x = 0; x < width; ++x) {
        std::memcpy(&row[1 + x * 4], rgba.data(), 4);
    }
    z_stream z{};
    deflateInit(&z, level);
    std::vector<std::uint8_t> idat;
    std::vector<std::uint8_t> chunk(1 << 20);
    for (std::uint32_t y = 0; y < height; ++y) {
        z.next_in = row.data();
        z.avail_in = static_cast<uInt>(row.size());
        const int flush = y + 1 == height ? Z_FINISH : Z_NO_FLUSH;
        do {
            z.next_out = chunk.data();
            z.avail_out = static_cast<uInt>(chunk.size());
            deflate(&z, flush);
            idat.insert(idat.end(), chunk.data(), chunk.data() + (chunk.size() - z.avail_out));
        } while (z.avail_out == 0);
    }
    deflateEnd(&z);
    png_chunk(out, "IDAT", idat);
    png_chunk(out, "IEND", {});
    return out;
}

const std::vector<std::uint8_t>& png_bomb() {
    static const std::vector<std::uint8_t> bomb = make_png(16384, 16384, {0, 0, 0, 0}, 9);
    return bomb;
}

Cube split_cube() {
    Cube cube;
    const glm::vec3 normals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        // In-plane axes with u x v = n, so (-u-v, u-v, u+v) winds counter-clockwise around n.
        const glm::vec3 u = std::abs(n.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
        const glm::vec3 v = glm::cross(n, u);
        const auto base = static_cast<std::uint32_t>(cube.positions.size());
        cube.positions.push_back(0.5f * (n - u - v));
        cube.positions.push_back(0.5f * (n + u - v));
        cube.positions.push_back(0.5f * (n + u + v));
        cube.positions.push_back(0.5f * (n - u + v));
        cube.indices.insert(cube.indices.end(),
                            {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return cube;
}

} // namespace ink::assets::fixtures
