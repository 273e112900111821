#pragma once
// TamSet: the Tonal Art Maps one style library's hatching styles use, packed into one RGBA8 2D
// array texture (frame texture 0, set 0 binding 2). A TAM of T tones is a ladder of T + 2
// nodes (0 paper white, t + 1 tone t, T + 1 full ink); it takes ceil((T + 1) / 3) layers,
// layer j holding nodes 3j .. 3j + 3 in R, G, B, A (the last node repeats past the end), so
// two adjacent nodes share a texel and a two-tone blend is one fetch. Mip m of every layer is
// the TAM level of that size (the generator's nested levels, mip 0 the largest); below the
// smallest level the mips are box-filtered, above the largest (a smaller TAM beside a larger
// one) its largest level is repeated texel by texel.

#include <ink/core/result.hpp>
#include <ink/gpu/types.hpp>
#include <ink/tam/tam.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ink::render {
class Renderer;
}

namespace ink::styles {

/// The renderer frame texture the TAM array is bound as (set 0, binding 2; tam.glsl's u_tam).
inline constexpr std::uint32_t TAM_FRAME_TEXTURE = 0;

/// The TAMs of one style library, and their GPU array.
class TamSet {
  public:
    /// Index of the default TAM (assets/tams/hatch); every set holds it first.
    static constexpr std::uint16_t DEFAULT = 0;
    /// Most TAMs one set holds.
    static constexpr std::size_t MAX_TAMS = 64;
    /// The built-in TAM names (assets/tams/NAME).
    static std::span<const std::string_view> builtin_names();

    /// Registers the TAM `spec` names: a built-in name, or a TAM folder (tam.json +
    /// tone{T}_{SIZE}.png), relative to `relative_to` when that is a folder, else to the current
    /// directory. Loads and validates it once; returns its index. Errors name the folder.
    Result<std::uint16_t> add(std::string_view spec, const std::filesystem::path& relative_to = {});
    /// Registers a TAM already in memory under `key` (tests); the default TAM loads first.
    Result<std::uint16_t> add(tam::Tam tam, std::string key);

    /// TAMs registered.
    [[nodiscard]] std::size_t size() const { return m_entries.size(); }
    /// The folder or key a TAM was registered under.
    [[nodiscard]] const std::string& key(std::uint16_t index) const;
    /// Tones T of a TAM.
    [[nodiscard]] int tones(std::uint16_t index) const;
    /// The first array layer of a TAM.
    [[nodiscard]] std::uint32_t first_layer(std::uint16_t index) const;
    /// Layers of every TAM together.
    [[nodiscard]] std::uint32_t layers() const;
    /// Mean brightness (1 - mean ink) of each ladder node of a TAM at its finest level: 1 for
    /// paper, the measured tones, 0 for full ink.
    [[nodiscard]] std::vector<float> node_brightness(std::uint16_t index) const;
    /// Whether a TAM is in the array the GPU has (registered before the last upload()).
    [[nodiscard]] bool uploaded(std::uint16_t index) const { return index < m_uploaded; }

    /// The packed array: side of mip 0, mip count, and per mip the texels of every layer
    /// (layer after layer, RGBA8, tightly packed).
    struct Atlas {
        std::uint32_t size = 0;
        std::uint32_t mips = 0;
        std::uint32_t layers = 0;
        std::vector<std::vector<std::uint8_t>> texels; ///< [mip]
    };
    /// Builds the packed array of every registered TAM (CPU only).
    [[nodiscard]] Atlas build_atlas() const;

    /// Loads the default TAM when the set is empty, then, when TAMs were registered since the
    /// last call, uploads the array and makes it the renderer's frame texture 0.
    Result<void> upload(render::Renderer& renderer);

  private:
    struct Entry {
        std::string key;
        tam::Tam tam;
        std::uint32_t first_layer = 0;
    };
    Result<void> ensure_default();
    std::vector<Entry> m_entries;
    std::size_t m_uploaded = 0;
    gpu::ImageId m_image;
};

/// Packed layers a TAM of `tones` tones takes: ceil((tones + 1) / 3).
std::uint32_t tam_layers(int tones);

} // namespace ink::styles
