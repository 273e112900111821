#pragma once
// One resolution level during generation: paper brightness, its image pyramid and the
// multi-scale deficit field that candidate fitness reads. Internal to ink_tam.

#include <ink/tam/stroke.hpp>

#include <cstdint>
#include <vector>

namespace ink::tam::detail {

/// A pixel a stroke touches and the ink it lays there.
struct Covered {
    std::uint32_t index; ///< y * size + x
    float ink;           ///< coverage in (0, 1]
};

/// Paper brightness B (1 = white) of one level, composited with "over": B *= 1 - ink.
/// Keeps the box pyramid of B (down to a 4x4 grid) and, for every evaluation resolution k,
/// the deficit field D_k(x) = mean over pyramid levels p > k of (target - ink_p) / target at
/// x's ancestor (p = k alone without the pyramid), updated from the cells a stroke changes.
class Canvas {
  public:
    /// size: power of two >= 8; pyramid: false keeps only the p = k term (the no-pyramid
    /// variant); resolutions: how many D_k fields to keep (1 for pixel-width styles).
    Canvas(int size, bool pyramid, int resolutions);

    /// Image side in pixels.
    [[nodiscard]] int size() const { return m_size; }
    /// Mean ink coverage of the base image (0 = white, 1 = full ink).
    [[nodiscard]] double tone() const { return m_ink_sum / static_cast<double>(m_size * m_size); }
    /// Sets the tone the deficits aim at and rebuilds them.
    void set_target(double target);
    /// Paper brightness at pyramid level k (k = 0 is the image).
    [[nodiscard]] const float* paper(int k) const { return m_paper[k].data(); }
    /// Deficit field at resolution k (k < resolutions).
    [[nodiscard]] const float* deficit(int k) const { return m_deficit[k].data(); }
    /// Composites a stroke's pixels and updates pyramid and deficits where they changed.
    void add(const std::vector<Covered>& pixels);
    /// Composites one stroke drawn at this level's size.
    void add(const Stroke& stroke);
    /// Clears to white paper (keeps the target).
    void clear();

  private:
    [[nodiscard]] float deficit_of(int p, std::uint32_t cell) const;
    void rebuild_deficits();

    int m_size;
    int m_levels; // pyramid levels p = 0 .. m_levels - 1
    int m_resolutions;
    double m_ink_sum = 0.0;
    double m_target = 0.5;
    std::vector<std::vector<float>> m_paper;   // [p]
    std::vector<std::vector<float>> m_h;       // [p] max(0, target - ink) / target
    std::vector<std::vector<float>> m_deficit; // [k]
    std::vector<float> m_weight;               // [k] 1 / number of terms in D_k
    std::vector<int> m_first;                  // [k] first pyramid level in D_k
    std::vector<int> m_last;                   // [k] last pyramid level in D_k
    std::vector<std::vector<std::uint32_t>> m_dirty;
    std::vector<std::vector<std::uint8_t>> m_mark;
    std::vector<Covered> m_scratch;
};

} // namespace ink::tam::detail
