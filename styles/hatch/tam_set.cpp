#include "hatch/tam_set.hpp"

#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/render/renderer.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <system_error>

namespace ink::styles {
namespace {

constexpr std::array<std::string_view, 4> BUILTIN = {"hatch", "crosshatch", "stipple", "splotch"};

// One grey image of side `size` (255 = paper).
struct Grey {
    int size = 0;
    std::vector<std::uint8_t> pixels;
};

// 2x2 box filter (rounded): the mean tone survives, so coarse mips keep the TAM's tones.
Grey halve(const Grey& in) {
    Grey out;
    out.size = std::max(1, in.size / 2);
    out.pixels.resize(static_cast<std::size_t>(out.size) * static_cast<std::size_t>(out.size));
    for (int y = 0; y < out.size; ++y) {
        for (int x = 0; x < out.size; ++x) {
            int sum = 0;
            for (int d = 0; d < 4; ++d) {
                const int sx = std::min(in.size - 1, 2 * x + (d & 1));
                const int sy = std::min(in.size - 1, 2 * y + (d >> 1));
                sum += in.pixels[static_cast<std::size_t>(sy * in.size + sx)];
            }
            out.pixels[static_cast<std::size_t>(y * out.size + x)] =
                static_cast<std::uint8_t>((sum + 2) / 4);
        }
    }
    return out;
}

// Texel repetition up to `size` (a TAM smaller than the array's mip 0).
Grey enlarge(const tam::TamImage& img, int size) {
    Grey out;
    out.size = size;
    out.pixels.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    const int f = size / img.size;
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            out.pixels[static_cast<std::size_t>(y * size + x)] =
                img.pixels[static_cast<std::size_t>((y / f) * img.size + x / f)];
        }
    }
    return out;
}

// The mips (mip 0 of side `size`) of tone t of a TAM.
std::vector<Grey> tone_mips(const tam::Tam& t, int tone, int size, std::uint32_t mips) {
    std::vector<Grey> out;
    for (std::uint32_t m = 0; m < mips; ++m) {
        const int side = std::max(1, size >> m);
        const tam::TamImage* level = nullptr;
        for (int l = 0; l < t.params.levels; ++l) {
            if (t.image(tone, l).size == side) {
                level = &t.image(tone, l);
            }
        }
        const tam::TamImage& finest = t.image(tone, t.params.levels - 1);
        if (level != nullptr) {
            out.push_back({side, level->pixels});
        } else if (side > finest.size) {
            out.push_back(enlarge(finest, side));
        } else {
            out.push_back(halve(out.back()));
        }
    }
    return out;
}

} // namespace

std::uint32_t tam_layers(int tones) {
    return static_cast<std::uint32_t>(tones + 3) / 3; // ceil((T + 1) / 3)
}

std::span<const std::string_view> TamSet::builtin_names() {
    return BUILTIN;
}

Result<void> TamSet::ensure_default() {
    if (!m_entries.empty()) {
        return {};
    }
    const std::filesystem::path dir = tam::default_tam_dir(tam::Style::Hatch);
    auto loaded = tam::load_tam(dir);
    if (!loaded) {
        return error(loaded.error().kind, "the default TAM: " + loaded.error().message);
    }
    m_entries.push_back({std::string(BUILTIN[0]), std::move(*loaded), 0});
    return {};
}

Result<std::uint16_t> TamSet::add(std::string_view spec, const std::filesystem::path& relative_to) {
    INK_TRY(ensure_default());
    std::filesystem::path dir;
    std::string key(spec);
    if (std::find(BUILTIN.begin(), BUILTIN.end(), spec) != BUILTIN.end()) {
        dir = tam::default_tam_dir(*tam::parse_style(spec));
    } else if (spec.find('/') == std::string_view::npos && spec != "." && spec != "..") {
        std::string names;
        for (std::string_view n : BUILTIN) {
            names += (names.empty() ? "" : ", ") + std::string(n);
        }
        return error(ErrorKind::InvalidInput,
                     "\"" + key + "\" is neither a TAM name (" + names +
                         ") nor a folder (write a path with a '/', e.g. \"./" + key + "\")");
    } else {
        dir = std::filesystem::path(key);
        std::error_code ec;
        if (dir.is_relative() && !relative_to.empty() &&
            std::filesystem::is_directory(relative_to, ec)) {
            dir = relative_to / dir;
        }
        dir = std::filesystem::weakly_canonical(std::filesystem::absolute(dir, ec), ec);
        key = dir.string();
    }
    if (dir.empty()) {
        return error(ErrorKind::InvalidInput, "\"" + std::string(spec) + "\": not a TAM folder");
    }
    for (std::size_t i = 0; i < m_entries.size(); ++i) {
        if (m_entries[i].key == key) {
            return static_cast<std::uint16_t>(i);
        }
    }
    auto loaded = tam::load_tam(dir);
    if (!loaded) {
        return loaded.error();
    }
    return add(std::move(*loaded), key);
}

Result<std::uint16_t> TamSet::add(tam::Tam t, std::string key) {
    INK_TRY(ensure_default());
    if (m_entries.size() >= MAX_TAMS) {
        return error(ErrorKind::InvalidInput, key + ": too many TAMs in one scene (at most 64)");
    }
    const std::uint32_t first = layers();
    m_entries.push_back({std::move(key), std::move(t), first});
    return static_cast<std::uint16_t>(m_entries.size() - 1);
}

const std::string& TamSet::key(std::uint16_t index) const {
    INK_CHECK(index < m_entries.size(), "TAM index out of range");
    return m_entries[index].key;
}

int TamSet::tones(std::uint16_t index) const {
    // Before the default TAM is loaded (no upload yet) it is the 6-tone default.
    return index < m_entries.size() ? m_entries[index].tam.params.tones : 6;
}

std::uint32_t TamSet::first_layer(std::uint16_t index) const {
    return index < m_entries.size() ? m_entries[index].first_layer : 0;
}

std::uint32_t TamSet::layers() const {
    if (m_entries.empty()) {
        return 0;
    }
    const Entry& last = m_entries.back();
    return last.first_layer + tam_layers(last.tam.params.tones);
}

std::vector<float> TamSet::node_brightness(std::uint16_t index) const {
    INK_CHECK(index < m_entries.size(), "TAM index out of range");
    const tam::Tam& t = m_entries[index].tam;
    std::vector<float> out = {1.0f};
    for (int tone = 0; tone < t.params.tones; ++tone) {
        out.push_back(static_cast<float>(1.0 - t.image(tone, t.params.levels - 1).measured));
    }
    out.push_back(0.0f);
    return out;
}

TamSet::Atlas TamSet::build_atlas() const {
    Atlas a;
    int size = 1;
    for (const Entry& e : m_entries) {
        size = std::max(size, e.tam.params.size);
    }
    a.size = static_cast<std::uint32_t>(size);
    a.mips = static_cast<std::uint32_t>(std::bit_width(a.size));
    // A single layer would get a 2D view; the shaders sample a 2D array.
    a.layers = std::max<std::uint32_t>(2, layers());
    a.texels.resize(a.mips);
    for (std::uint32_t m = 0; m < a.mips; ++m) {
        const std::size_t side = std::max(1u, a.size >> m);
        a.texels[m].assign(side * side * 4 * a.layers, 0);
    }
    for (const Entry& e : m_entries) {
        const int tones = e.tam.params.tones;
        std::vector<std::vector<Grey>> nodes; // [node][mip]
        nodes.emplace_back();
        for (std::uint32_t m = 0; m < a.mips; ++m) {
            const int side = std::max(1, size >> m);
            nodes.back().push_back(
                {side, std::vector<std::uint8_t>(static_cast<std::size_t>(side * side), 255)});
        }
        for (int t = 0; t < tones; ++t) {
            nodes.push_back(tone_mips(e.tam, t, size, a.mips));
        }
        nodes.emplace_back();
        for (std::uint32_t m = 0; m < a.mips; ++m) {
            const int side = std::max(1, size >> m);
            nodes.back().push_back(
                {side, std::vector<std::uint8_t>(static_cast<std::size_t>(side * side), 0)});
        }
        const std::size_t last = nodes.size() - 1;
        for (std::uint32_t j = 0; j < tam_layers(tones); ++j) {
            const std::uint32_t layer = e.first_layer + j;
            for (std::uint32_t m = 0; m < a.mips; ++m) {
                const std::size_t texels = static_cast<std::size_t>(nodes[0][m].size) *
                                           static_cast<std::size_t>(nodes[0][m].size);
                std::uint8_t* out = &a.texels[m][texels * 4 * layer];
                for (std::size_t c = 0; c < 4; ++c) {
                    const std::vector<std::uint8_t>& src =
                        nodes[std::min<std::size_t>(3 * j + c, last)][m].pixels;
                    for (std::size_t i = 0; i < texels; ++i) {
                        out[i * 4 + c] = src[i];
                    }
                }
            }
        }
    }
    return a;
}

Result<void> TamSet::upload(render::Renderer& renderer) {
    INK_TRY(ensure_default());
    if (m_uploaded == m_entries.size() && m_image.valid() &&
        renderer.frame_texture(TAM_FRAME_TEXTURE) == m_image) {
        return {};
    }
    const Atlas a = build_atlas();
    gpu::Device& device = renderer.device();
    auto image = device.create_image(
        {a.size, a.size, a.layers, a.mips, gpu::Format::RGBA8Unorm, gpu::IMAGE_SAMPLED, "TAMs"});
    if (!image) {
        return image.error();
    }
    for (std::uint32_t m = 0; m < a.mips; ++m) {
        const std::size_t bytes = a.texels[m].size() / a.layers;
        for (std::uint32_t layer = 0; layer < a.layers; ++layer) {
            const auto texels = std::as_bytes(std::span(a.texels[m])).subspan(layer * bytes, bytes);
            if (auto w = device.write_image(*image, texels, layer, m); !w) {
                device.destroy(*image);
                return w;
            }
        }
    }
    // Bilinear within the nearest mip, repeating: the TAM tiles and its nested mips keep strokes
    // about one texel per pixel as the surface recedes. Nested levels hold the same tone, so the
    // mip switch barely shows; blending two mips (trilinear) cost 0.1 x plain more on lavapipe
    // (docs/perf.md).
    auto sampler =
        device.create_sampler({gpu::SamplerDesc::Filter::Linear, gpu::SamplerDesc::Filter::Linear,
                               gpu::SamplerDesc::Filter::Nearest, gpu::SamplerDesc::Wrap::Repeat,
                               gpu::SamplerDesc::Wrap::Repeat, 1.0f});
    if (!sampler) {
        device.destroy(*image);
        return sampler.error();
    }
    renderer.set_frame_texture(TAM_FRAME_TEXTURE, *image, *sampler);
    m_image = *image;
    m_uploaded = m_entries.size();
    log::info("styles", "{} TAM(s) uploaded: {} layers of {} px, {} mips", m_entries.size(),
              a.layers, a.size, a.mips);
    return {};
}

} // namespace ink::styles
