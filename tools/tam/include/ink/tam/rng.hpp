#pragma once
// Deterministic random numbers for TAM generation: xoshiro256** seeded through splitmix64, with
// our own distributions, so a seed gives the same strokes on every standard library.

#include <cstdint>

namespace ink::tam {

/// splitmix64 step: mixes a 64-bit state; used to seed Rng and to derive sub-seeds.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/// xoshiro256** generator; identical sequences on every platform and compiler.
class Rng {
  public:
    /// Seeds the four state words from splitmix64(seed).
    explicit constexpr Rng(std::uint64_t seed) {
        std::uint64_t sm = seed;
        for (auto& word : m_state) {
            word = splitmix64(sm);
        }
    }

    /// Next raw 64-bit value.
    constexpr std::uint64_t next_u64() {
        const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9;
        const std::uint64_t t = m_state[1] << 17;
        m_state[2] ^= m_state[0];
        m_state[3] ^= m_state[1];
        m_state[1] ^= m_state[2];
        m_state[0] ^= m_state[3];
        m_state[2] ^= t;
        m_state[3] = rotl(m_state[3], 45);
        return result;
    }

    /// Uniform double in [0, 1) from the top 53 bits.
    constexpr double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

    /// Uniform double in [lo, hi).
    constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

    /// Uniform integer in [0, n) for n > 0 (multiply-shift; bias below 2^-32 for our n).
    constexpr std::uint32_t below(std::uint32_t n) {
        return static_cast<std::uint32_t>(((next_u64() >> 32) * n) >> 32);
    }

  private:
    static constexpr std::uint64_t rotl(std::uint64_t x, int k) {
        return (x << k) | (x >> (64 - k));
    }
    std::uint64_t m_state[4]{};
};

} // namespace ink::tam
