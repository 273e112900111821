#include "glb.hpp"

#include <string>

namespace ink::assets::detail {
namespace {

constexpr std::uint32_t MAGIC = 0x46546C67;      // "glTF"
constexpr std::uint32_t CHUNK_JSON = 0x4E4F534A; // "JSON"
constexpr std::uint32_t CHUNK_BIN = 0x004E4942;  // "BIN\0"
constexpr std::size_t HEADER_BYTES = 12;
constexpr std::size_t CHUNK_HEADER_BYTES = 8;

std::uint32_t read_u32(const unsigned char* p) {
    // GLB is little-endian; assemble bytes so the host's order does not matter.
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

void write_u32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        out.push_back(static_cast<unsigned char>(v >> (8 * i)));
    }
}

} // namespace

bool is_glb(std::span<const unsigned char> bytes) {
    return bytes.size() >= 4 && read_u32(bytes.data()) == MAGIC;
}

std::optional<GlbChunks> parse_glb(std::span<const unsigned char> bytes, Diagnostics& diag) {
    if (bytes.size() < HEADER_BYTES) {
        diag.error("GLB", "file ends inside the 12-byte header");
        return std::nullopt;
    }
    if (read_u32(bytes.data()) != MAGIC) {
        diag.error("GLB", "bad magic (not \"glTF\")");
        return std::nullopt;
    }
    const std::uint32_t version = read_u32(bytes.data() + 4);
    if (version != 2) {
        diag.error("GLB", "container version " + std::to_string(version) + ", expected 2");
        return std::nullopt;
    }
    const std::uint32_t length = read_u32(bytes.data() + 8);
    if (length < HEADER_BYTES + CHUNK_HEADER_BYTES) {
        diag.error("GLB", "declared length " + std::to_string(length) +
                              " is too small for a header and a JSON chunk");
        return std::nullopt;
    }
    if (length > bytes.size()) {
        diag.error("GLB", "declared length " + std::to_string(length) + " but the file has " +
                              std::to_string(bytes.size()) + " bytes");
        return std::nullopt;
    }
    if (length < bytes.size()) {
        diag.warn("GLB",
                  std::to_string(bytes.size() - length) + " bytes after the declared end ignored");
    }

    GlbChunks chunks;
    chunks.stream = bytes.first(length);
    bool have_json = false;
    std::size_t index = 0;
    std::size_t offset = HEADER_BYTES;
    while (offset < length) {
        if (length - offset < CHUNK_HEADER_BYTES) {
            diag.error("GLB", "file ends inside a chunk header at byte " + std::to_string(offset));
            return std::nullopt;
        }
        const std::uint32_t chunk_length = read_u32(bytes.data() + offset);
        const std::uint32_t chunk_type = read_u32(bytes.data() + offset + 4);
        const std::size_t data = offset + CHUNK_HEADER_BYTES;
        const std::string where = "GLB chunk " + std::to_string(index);
        if (chunk_length > length - data) {
            diag.error(where, "length " + std::to_string(chunk_length) + " runs past the file end");
            return std::nullopt;
        }
        if (chunk_length % 4 != 0) {
            diag.error(where, "length " + std::to_string(chunk_length) + " is not a multiple of 4");
            return std::nullopt;
        }
        const unsigned char* begin = bytes.data() + data;
        if (index == 0) {
            if (chunk_type != CHUNK_JSON) {
                diag.error(where, "the first chunk must be JSON");
                return std::nullopt;
            }
            if (chunk_length == 0) {
                diag.error(where, "the JSON chunk is empty");
                return std::nullopt;
            }
            chunks.json = std::string_view(reinterpret_cast<const char*>(begin), chunk_length);
            have_json = true;
        } else if (chunk_type == CHUNK_JSON) {
            diag.error(where, "a second JSON chunk");
            return std::nullopt;
        } else if (chunk_type == CHUNK_BIN) {
            if (index != 1) {
                diag.error(where, "the BIN chunk must directly follow the JSON chunk");
                return std::nullopt;
            }
            if (chunk_length > 0) {
                chunks.bin = std::span<const unsigned char>(begin, chunk_length);
            } else {
                diag.warn(where, "empty BIN chunk ignored");
                chunks.canonical = false;
            }
        } else {
            // Unknown chunk types are allowed and skipped; tinygltf does not skip them.
            chunks.canonical = false;
        }
        offset = data + chunk_length;
        ++index;
    }
    if (!have_json) {
        diag.error("GLB", "no JSON chunk");
        return std::nullopt;
    }
    return chunks;
}

std::vector<unsigned char> build_glb(std::string_view json,
                                     std::optional<std::span<const unsigned char>> bin) {
    const std::size_t json_padded = (json.size() + 3) / 4 * 4;
    const std::size_t bin_padded = bin ? (bin->size() + 3) / 4 * 4 : 0;
    const std::size_t total = HEADER_BYTES + CHUNK_HEADER_BYTES + json_padded +
                              (bin ? CHUNK_HEADER_BYTES + bin_padded : 0);
    std::vector<unsigned char> out;
    out.reserve(total);
    write_u32(out, MAGIC);
    write_u32(out, 2);
    write_u32(out, static_cast<std::uint32_t>(total));
    write_u32(out, static_cast<std::uint32_t>(json_padded));
    write_u32(out, CHUNK_JSON);
    out.insert(out.end(), json.begin(), json.end());
    out.resize(out.size() + (json_padded - json.size()), ' ');
    if (bin) {
        write_u32(out, static_cast<std::uint32_t>(bin_padded));
        write_u32(out, CHUNK_BIN);
        out.insert(out.end(), bin->begin(), bin->end());
        out.resize(out.size() + (bin_padded - bin->size()), 0);
    }
    return out;
}

} // namespace ink::assets::detail
