#pragma once
// hatch and combined: Tonal Art Maps on surfaces (hatch.frag), the TAM chosen per object, its
// tone per pixel from the paper's lighting; combined multiplies the cel colour by it (eq. 16).
// Parameters in HatchParams (+ CombinedParams and CelParams for combined); both styles share
// one TamSet, uploaded as the renderer's frame texture 0 at load.

#include "hatch/tam_set.hpp"

#include <ink/render/style_program.hpp>
#include <ink/styles/cel_params.hpp>
#include <ink/styles/hatch_params.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace ink::styles {

/// Specialisation constant ids of hatch.frag.
inline constexpr std::uint32_t HATCH_CONSTANT_BLEND = 0;
inline constexpr std::uint32_t HATCH_CONSTANT_COORDS = 1;
inline constexpr std::uint32_t HATCH_CONSTANT_COMBINE = 2;
inline constexpr std::uint32_t HATCH_CONSTANT_CEL_MODE = 3;
inline constexpr std::uint32_t HATCH_CONSTANT_SHADES = 4;
inline constexpr std::uint32_t HATCH_CONSTANT_BANDS = 5;

/// hatch.frag's COMBINE values.
enum class HatchCombine : std::uint32_t { None = 0, CelThenHatch = 1, HatchThenCel = 2 };

/// Key bits: blend (bits 0-1), coordinates (2-3); combined adds the cel model (4-5), the order
/// (6) and n_s or the band count (8-12).
struct HatchKey {
    HatchBlend blend = HatchBlend::TwoTone;
    HatchCoords coords = HatchCoords::Uv;
    CelModel cel = CelModel::Hsl;
    CombineOrder order = CombineOrder::CelThenHatch;
    std::uint32_t levels = DEFAULT_SHADES; ///< n_s (rgb, hsl) or bands

    [[nodiscard]] std::uint32_t pack() const;
    static HatchKey unpack(std::uint32_t bits);
};

/// Reads the hatching keys present in `in`: "tam" (a built-in name or a folder, registered in
/// `tams`), "hatch_scale" (0, 1000], "blend" (table1, two-tone, six-way), "coords" (uv, object,
/// screen). table1 and six-way need a 6-tone TAM.
Result<void> parse_hatch_params(JsonReader& in, HatchParams& out, TamSet& tams);

/// The hatch style, or combined when `combined`.
class HatchStyle final : public render::StyleProgram {
  public:
    HatchStyle(std::shared_ptr<TamSet> tams, bool combined)
        : m_tams(std::move(tams)), m_combined(combined) {}
    /// "hatch" or "combined".
    [[nodiscard]] std::string_view name() const override;
    Result<void> parse(JsonReader& in, render::StyleParams& out) const override;
    [[nodiscard]] std::uint32_t key_bits(const ecs::World& world, ecs::Entity e) const override;
    [[nodiscard]] std::uint32_t default_bits() const override;
    void write_object(const ecs::World& world, ecs::Entity e,
                      render::StyleData& out) const override;
    [[nodiscard]] gpu::PipelineDesc specialize(const render::PipelineKey& key,
                                               const render::SceneTargets& targets) const override;
    /// Uploads the TAM set when it changed.
    Result<void> prepare_gpu(render::Renderer& renderer) const override;

    /// The key of these parameters (blend falls back to two-tone for a TAM without 6 tones).
    [[nodiscard]] HatchKey key_of(const HatchParams& hatch, const CombinedParams& combined,
                                  const CelParams& cel) const;
    /// The TAM set this style draws from.
    [[nodiscard]] TamSet& tams() const { return *m_tams; }

  private:
    std::shared_ptr<TamSet> m_tams;
    bool m_combined;
    mutable bool m_warned = false; // a TAM drawn before its upload, logged once
};

/// Adds hatch and combined, sharing one TAM set, to `programs` (styles/builtin.cpp).
void add_hatch_styles(std::vector<std::unique_ptr<render::StyleProgram>>& programs);

} // namespace ink::styles
