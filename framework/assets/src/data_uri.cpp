#include "data_uri.hpp"

#include <array>

namespace ink::assets::detail {
namespace {

constexpr std::string_view ALPHABET =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int base64_value(char c) {
    if (c >= 'A' && c <= 'Z') {
        return c - 'A';
    }
    if (c >= 'a' && c <= 'z') {
        return c - 'a' + 26;
    }
    if (c >= '0' && c <= '9') {
        return c - '0' + 52;
    }
    if (c == '+') {
        return 62;
    }
    if (c == '/') {
        return 63;
    }
    return -1;
}

// Payload without its trailing '=' padding, or nullopt if padding is malformed.
std::optional<std::string_view> strip_padding(std::string_view payload) {
    std::size_t end = payload.size();
    int pad = 0;
    while (end > 0 && payload[end - 1] == '=' && pad < 2) {
        --end;
        ++pad;
    }
    if (pad > 0 && payload.size() % 4 != 0) {
        return std::nullopt;
    }
    return payload.substr(0, end);
}

} // namespace

int hex_value(char c) {
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;
}

std::optional<DataUri> parse_data_uri(std::string_view uri) {
    if (uri.size() < 5) {
        return std::nullopt;
    }
    const std::size_t comma = uri.find(',');
    if (comma == std::string_view::npos) {
        return std::nullopt;
    }
    DataUri out;
    std::string_view header = uri.substr(5, comma - 5);
    if (header.ends_with(";base64")) {
        out.base64 = true;
        header.remove_suffix(7);
    }
    out.media_type = header.substr(0, header.find(';'));
    out.payload = uri.substr(comma + 1);
    return out;
}

std::optional<std::uint64_t> decoded_size(const DataUri& uri) {
    if (uri.base64) {
        const std::optional<std::string_view> body = strip_padding(uri.payload);
        if (!body) {
            return std::nullopt;
        }
        for (char c : *body) {
            if (base64_value(c) < 0) {
                return std::nullopt;
            }
        }
        if (body->size() % 4 == 1) {
            return std::nullopt;
        }
        return body->size() / 4 * 3 + (body->size() % 4 == 0 ? 0 : body->size() % 4 - 1);
    }
    std::uint64_t size = 0;
    for (std::size_t i = 0; i < uri.payload.size(); ++i, ++size) {
        if (uri.payload[i] == '%') {
            if (i + 2 >= uri.payload.size() || hex_value(uri.payload[i + 1]) < 0 ||
                hex_value(uri.payload[i + 2]) < 0) {
                return std::nullopt;
            }
            i += 2;
        }
    }
    return size;
}

std::optional<std::vector<unsigned char>> decode(const DataUri& uri) {
    const std::optional<std::uint64_t> size = decoded_size(uri);
    if (!size) {
        return std::nullopt;
    }
    std::vector<unsigned char> out;
    out.reserve(static_cast<std::size_t>(*size));
    if (uri.base64) {
        const std::string_view body = *strip_padding(uri.payload);
        std::uint32_t bits = 0;
        int count = 0;
        for (char c : body) {
            bits = bits << 6 | static_cast<std::uint32_t>(base64_value(c));
            if (++count == 4) {
                out.push_back(static_cast<unsigned char>(bits >> 16));
                out.push_back(static_cast<unsigned char>(bits >> 8));
                out.push_back(static_cast<unsigned char>(bits));
                bits = 0;
                count = 0;
            }
        }
        if (count == 2) {
            out.push_back(static_cast<unsigned char>(bits >> 4));
        } else if (count == 3) {
            out.push_back(static_cast<unsigned char>(bits >> 10));
            out.push_back(static_cast<unsigned char>(bits >> 2));
        }
        return out;
    }
    for (std::size_t i = 0; i < uri.payload.size(); ++i) {
        if (uri.payload[i] == '%') {
            out.push_back(static_cast<unsigned char>(hex_value(uri.payload[i + 1]) * 16 +
                                                     hex_value(uri.payload[i + 2])));
            i += 2;
        } else {
            out.push_back(static_cast<unsigned char>(uri.payload[i]));
        }
    }
    return out;
}

std::string base64_encode(std::span<const unsigned char> bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const std::uint32_t v =
            std::uint32_t{bytes[i]} << 16 | std::uint32_t{bytes[i + 1]} << 8 | bytes[i + 2];
        for (int shift = 18; shift >= 0; shift -= 6) {
            out += ALPHABET[(v >> shift) & 63];
        }
    }
    if (i + 1 == bytes.size()) {
        const std::uint32_t v = std::uint32_t{bytes[i]} << 16;
        out += ALPHABET[(v >> 18) & 63];
        out += ALPHABET[(v >> 12) & 63];
        out += "==";
    } else if (i + 2 == bytes.size()) {
        const std::uint32_t v = std::uint32_t{bytes[i]} << 16 | std::uint32_t{bytes[i + 1]} << 8;
        out += ALPHABET[(v >> 18) & 63];
        out += ALPHABET[(v >> 12) & 63];
        out += ALPHABET[(v >> 6) & 63];
        out += '=';
    }
    return out;
}

bool tinygltf_decodes(std::string_view uri) {
    static constexpr std::array<std::string_view, 7> PREFIXES = {
        "data:application/octet-stream;base64,",
        "data:image/jpeg;base64,",
        "data:image/png;base64,",
        "data:image/bmp;base64,",
        "data:image/gif;base64,",
        "data:text/plain;base64,",
        "data:application/gltf-buffer;base64,"};
    for (std::string_view prefix : PREFIXES) {
        if (uri.starts_with(prefix)) {
            return true;
        }
    }
    return false;
}

} // namespace ink::assets::detail
