#pragma once
// RFC 2397 data: URIs. tinygltf 2.7.0 decodes only `;base64` URIs with a few media types and
// takes any other data: URI for a file name; we check lengths and rewrite those it cannot read.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ink::assets::detail {

/// The value of a hex digit (either case); -1 for any other character.
int hex_value(char c);

/// The parts of a data: URI.
struct DataUri {
    std::string_view media_type; ///< may be empty
    bool base64 = false;
    std::string_view payload; ///< after the comma, still encoded
};

/// Splits a data: URI; nullopt if it has no comma.
std::optional<DataUri> parse_data_uri(std::string_view uri);

/// Decoded size without decoding; nullopt for characters outside the encoding.
std::optional<std::uint64_t> decoded_size(const DataUri& uri);

/// Decodes the payload (base64, or percent-encoded text); nullopt when malformed.
std::optional<std::vector<unsigned char>> decode(const DataUri& uri);

/// Standard base64 with padding.
std::string base64_encode(std::span<const unsigned char> bytes);

/// Whether tinygltf 2.7.0 decodes this URI itself (one of the prefixes it knows).
bool tinygltf_decodes(std::string_view uri);

} // namespace ink::assets::detail
