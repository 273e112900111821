#include <ink/core/hash.hpp>
#include <ink/gpu/pipeline_desc.hpp>
#include <ink/gpu/types.hpp>

#include <cstring>

namespace ink::gpu {

std::uint32_t format_bytes(Format format) {
    switch (format) {
    case Format::Undefined:
        return 0;
    case Format::R8Unorm:
        return 1;
    case Format::RGBA8Unorm:
    case Format::RGBA8Srgb:
    case Format::BGRA8Unorm:
    case Format::BGRA8Srgb:
    case Format::R32Uint:
    case Format::D32Float:
        return 4;
    case Format::RGBA16Float:
    case Format::RG32Uint:
        return 8;
    }
    return 0;
}

const char* format_name(Format format) {
    switch (format) {
    case Format::Undefined:
        return "undefined";
    case Format::R8Unorm:
        return "r8";
    case Format::RGBA8Unorm:
        return "rgba8";
    case Format::RGBA8Srgb:
        return "rgba8-srgb";
    case Format::BGRA8Unorm:
        return "bgra8";
    case Format::BGRA8Srgb:
        return "bgra8-srgb";
    case Format::RGBA16Float:
        return "rgba16f";
    case Format::R32Uint:
        return "r32ui";
    case Format::RG32Uint:
        return "rg32ui";
    case Format::D32Float:
        return "d32";
    }
    return "?";
}

namespace {
std::uint64_t mix(std::uint64_t h, const std::string& s) {
    h = hash_bytes(std::as_bytes(std::span(s.data(), s.size())), h);
    return hash_bytes(std::as_bytes(std::span("\0", 1)), h); // separator: "ab"+"c" != "a"+"bc"
}
template <class T>
std::uint64_t mix(std::uint64_t h, const T& v) {
    return hash_bytes(std::as_bytes(std::span<const T, 1>(&v, 1)), h);
}
} // namespace

std::uint64_t hash(const PipelineDesc& d) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    h = mix(h, d.vertex_shader);
    h = mix(h, d.fragment_shader);
    h = mix(h, d.vertex_layout);
    h = mix(h, d.cull);
    h = mix(h, d.front_face);
    h = mix(h, static_cast<std::uint8_t>(d.depth_test));
    h = mix(h, static_cast<std::uint8_t>(d.depth_write));
    h = mix(h, d.depth_compare);
    h = mix(h, d.color_count);
    for (std::uint32_t i = 0; i < d.color_count && i < MAX_COLOR_TARGETS; ++i) {
        h = mix(h, d.color_formats[i]);
        h = mix(h, d.blend[i]);
    }
    h = mix(h, d.depth_format);
    for (const SpecConstant& c : d.spec_constants) {
        h = mix(h, c.id);
        h = mix(h, c.value);
    }
    return h;
}

} // namespace ink::gpu
