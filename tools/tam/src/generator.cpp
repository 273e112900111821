// Stroke selection after Praun et al. 2001, "Real-Time Hatching", section 3.2, with an image
// pyramid in the fitness, stratified candidates and a forward or reverse order.
#include "canvas.hpp"
#include "thread_pool.hpp"

#include <ink/core/check.hpp>
#include <ink/tam/rng.hpp>
#include <ink/tam/tam.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

namespace ink::tam {
namespace {

using detail::Canvas;
using detail::Covered;
using detail::ThreadPool;

// A candidate may overshoot the target by this much on the level being filled and on the finer
// levels that also receive it; a level stops once it is within STOP_EPS below the target.
constexpr double GUARD_LEVEL = 0.003;
constexpr double GUARD_FINER = 0.008;
constexpr double STOP_EPS = 0.001;

struct Score {
    double fitness = 0.0;
    bool ok = false;
};

// Sort order of selection: higher fitness first, ties to the lower index (deterministic).
bool better(double fa, std::uint32_t ia, double fb, std::uint32_t ib) {
    return fa > fb || (fa == fb && ia < ib);
}

class Generator {
  public:
    explicit Generator(const TamParams& params)
        : m_params(params), m_pool(params.threads), m_rng(params.seed) {
        m_style =
            params.style_params ? *params.style_params : style_params(params.style, params.tones);
        m_targets = params.targets.empty() ? default_targets(params.tones) : params.targets;
        for (int l = 0; l < params.levels; ++l) {
            m_sizes.push_back(level_size(params, l));
            // Strokes chosen at level b are scored on level l at resolution l - b.
            m_canvas.emplace_back(m_sizes.back(), params.pyramid, l + 1);
        }
        m_scratch.resize(static_cast<std::size_t>(m_pool.size()));
        m_sets.resize(static_cast<std::size_t>(params.tones * params.levels));
        m_paper.resize(m_sets.size());
    }

    Tam run() {
        if (m_params.order == Order::Forward) {
            forward();
        } else {
            reverse();
        }
        Tam tam;
        tam.params = m_params;
        tam.params.progress = nullptr;
        tam.params.targets = m_targets;
        for (int l = 0; l < m_params.levels; ++l) {
            for (int t = 0; t < m_params.tones; ++t) {
                const auto i = index(t, l);
                TamImage img;
                img.tone = t;
                img.level = l;
                img.size = m_sizes[static_cast<std::size_t>(l)];
                img.pixels.resize(m_paper[i].size());
                for (std::size_t p = 0; p < m_paper[i].size(); ++p) {
                    img.pixels[p] = grey_of(1.0 - static_cast<double>(m_paper[i][p]));
                }
                img.target = m_targets[static_cast<std::size_t>(t)];
                img.measured = mean_tone(img.pixels);
                img.uniformity = block_uniformity(img.pixels, img.size);
                img.strokes = static_cast<int>(m_sets[i].size());
                tam.images.push_back(std::move(img));
            }
        }
        tam.strokes = std::move(m_strokes);
        tam.stroke_sets = std::move(m_sets);
        report(1.0);
        return tam;
    }

  private:
    [[nodiscard]] std::size_t index(int tone, int level) const {
        return static_cast<std::size_t>(level * m_params.tones + tone);
    }

    void report(double fraction) const {
        if (m_params.progress) {
            m_params.progress(std::clamp(fraction, 0.0, 1.0));
        }
    }

    // Eq. 2 of the paper, sum over TAM levels l and pyramid levels p of (T_pl^i - T_pl), with
    // the tone of a pyramid image measured against the target: darkness added to a cell counts
    // with the cell's signed deficit (target - ink) / target averaged over the coarser pyramid
    // levels, so strokes go where the image is light at every scale. The sum is divided by the
    // stroke's own ink, so ink laid on ink lowers the score (plus an explicit overlap penalty)
    // and long and short candidates compete on placement, not size.
    //
    // The candidate is rasterised once, at the level it is chosen for (`first`); a finer level
    // l is scored on its own pyramid at the matching resolution k = l - first, where each cell
    // is 2^k x 2^k of its pixels. A pixel-width stroke covers 2^-k of a cell there, a
    // texture-scaled one all of it. This keeps the work per candidate that of one level.
    Score evaluate(const Stroke& s, int first, int last, double target, int worker) {
        auto& scratch = m_scratch[static_cast<std::size_t>(worker)];
        const int side = m_sizes[static_cast<std::size_t>(first)];
        // Two simple loops (rasterise into a sized buffer, then accumulate) run faster than
        // one fused loop whose accumulators the compiler keeps in memory.
        const std::size_t bound = max_pixels(s, side);
        if (scratch.size() < bound) {
            scratch.resize(bound);
        }
        Covered* out = scratch.data();
        std::size_t count = 0;
        for_each_pixel(s, side, [&](std::uint32_t i, float a) {
            INK_ASSERT(count < bound);
            out[count++] = {i, a};
        });
        const double inv = 1.0 / (static_cast<double>(side) * side);
        double num = 0.0;
        double overlap = 0.0;
        double area = 0.0;
        for (int l = first; l <= last; ++l) {
            const Canvas& c = m_canvas[static_cast<std::size_t>(l)];
            const int k = l - first;
            const float scale =
                s.scaling == WidthScaling::Pixels ? 1.0f / static_cast<float>(1 << k) : 1.0f;
            const float* __restrict paper = c.paper(k);
            const float* __restrict deficit = c.deficit(k);
            float n = 0.0f;
            float o = 0.0f;
            float ar = 0.0f;
            float dark = 0.0f;
            for (std::size_t i = 0; i < count; ++i) {
                const Covered& px = out[i];
                const float a = px.ink * scale;
                const float added = a * paper[px.index];
                n += added * deficit[px.index];
                o += a - added;
                ar += a;
                dark += added;
            }
            const double guard = l == first ? GUARD_LEVEL : GUARD_FINER;
            if (c.tone() + dark * inv > target + guard) {
                return {};
            }
            num += n * inv;
            overlap += o * inv;
            area += ar * inv;
        }
        if (area <= 0.0) {
            return {};
        }
        return {(num - m_params.overlap_penalty * overlap) / area, true};
    }

    // Best candidate of the pool, or -1 when every one would overshoot.
    int select(const std::vector<Stroke>& pool, int first, int last, double target) {
        m_scores.assign(pool.size(), Score{});
        m_pool.run(static_cast<int>(pool.size()), [&](int worker, int begin, int end) {
            for (int i = begin; i < end; ++i) {
                m_scores[static_cast<std::size_t>(i)] =
                    evaluate(pool[static_cast<std::size_t>(i)], first, last, target, worker);
            }
        });
        int best = -1;
        for (std::size_t i = 0; i < m_scores.size(); ++i) {
            if (m_scores[i].ok &&
                (best < 0 ||
                 m_scores[i].fitness > m_scores[static_cast<std::size_t>(best)].fitness)) {
                best = static_cast<int>(i);
            }
        }
        return best;
    }

    // K candidates stratified over the image: one per cell of a jittered n x n grid, K of the
    // n^2 cells chosen at random, so the pool as a whole covers the image evenly. Once cross
    // strokes are allowed, pools alternate between the two families: a cross stroke always
    // crosses ink, so in a mixed pool the overlap penalty would never let one win.
    void make_pool(bool cross_allowed) {
        const std::uint8_t family = cross_allowed && (m_pools++ & 1u) == 1u ? 1 : 0;
        const int k = m_params.candidates;
        const int n = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(k))));
        m_cells.resize(static_cast<std::size_t>(n * n));
        std::iota(m_cells.begin(), m_cells.end(), 0u);
        for (int i = 0; i < k; ++i) {
            const auto j = i + static_cast<int>(m_rng.below(static_cast<std::uint32_t>(n * n - i)));
            std::swap(m_cells[static_cast<std::size_t>(i)], m_cells[static_cast<std::size_t>(j)]);
        }
        m_candidates.resize(static_cast<std::size_t>(k));
        const double cell = 1.0 / n;
        for (int i = 0; i < k; ++i) {
            const std::uint32_t c = m_cells[static_cast<std::size_t>(i)];
            Stroke& s = m_candidates[static_cast<std::size_t>(i)];
            s.x = static_cast<float>(
                (static_cast<double>(c % static_cast<unsigned>(n)) + m_rng.uniform()) * cell);
            s.y = static_cast<float>(
                (static_cast<double>(c / static_cast<unsigned>(n)) + m_rng.uniform()) * cell);
            s.x = std::min(s.x, std::nextafter(1.0f, 0.0f));
            s.y = std::min(s.y, std::nextafter(1.0f, 0.0f));
            s.family = family;
            const double dir = s.family == 1 ? m_style.cross_direction : m_style.direction;
            s.angle =
                static_cast<float>(dir + m_style.angle_jitter * (2.0 * m_rng.uniform() - 1.0));
            s.length = static_cast<float>(m_rng.uniform(m_style.length_min, m_style.length_max));
            s.width = static_cast<float>(m_rng.uniform(m_style.width_min, m_style.width_max));
            s.taper = static_cast<float>(m_rng.uniform(0.0, m_style.taper_max));
            s.ink = static_cast<float>(m_rng.uniform(m_style.ink_min, m_style.ink_max));
            s.shape = m_style.shape;
            s.scaling = m_style.scaling;
        }
    }

    std::uint32_t accept(const Stroke& s, int first, int last) {
        const auto id = static_cast<std::uint32_t>(m_strokes.size());
        m_strokes.push_back(s);
        m_birth.push_back(first);
        for (int l = first; l <= last; ++l) {
            m_canvas[static_cast<std::size_t>(l)].add(s);
        }
        return id;
    }

    [[nodiscard]] bool cross_allowed(int tone) const {
        return m_style.cross_start_tone >= 0 && tone >= m_style.cross_start_tone;
    }

    // Praun et al.'s order: tone by tone from light to dark, each tone from the coarsest level
    // to the finest; a stroke chosen at level l goes into every finer level and darker tone.
    void forward() {
        const int tones = m_params.tones;
        const int levels = m_params.levels;
        for (int t = 0; t < tones; ++t) {
            const double target = m_targets[static_cast<std::size_t>(t)];
            const double previous = t > 0 ? m_targets[static_cast<std::size_t>(t - 1)] : 0.0;
            for (auto& c : m_canvas) {
                c.set_target(target);
            }
            for (int l = 0; l < levels; ++l) {
                Canvas& c = m_canvas[static_cast<std::size_t>(l)];
                while (c.tone() < target - STOP_EPS) {
                    make_pool(cross_allowed(t));
                    const int best = select(m_candidates, l, levels - 1, target);
                    if (best < 0) {
                        break;
                    }
                    accept(m_candidates[static_cast<std::size_t>(best)], l, levels - 1);
                    const double within = (c.tone() - previous) / (target - previous);
                    report((t * levels + l + std::clamp(within, 0.0, 1.0)) / (tones * levels));
                }
            }
            for (int l = 0; l < levels; ++l) {
                const float* paper = m_canvas[static_cast<std::size_t>(l)].paper(0);
                const auto n = static_cast<std::size_t>(m_sizes[static_cast<std::size_t>(l)]);
                m_paper[index(t, l)].assign(paper, paper + n * n);
                auto& set = m_sets[index(t, l)];
                for (std::uint32_t id = 0; id < m_strokes.size(); ++id) {
                    if (m_birth[id] <= l) {
                        set.push_back(id);
                    }
                }
            }
        }
    }

    // The paper's proposed alternative: choose every stroke on the finest, darkest image, then
    // extract nested subsets for coarser and lighter images greedily with the same fitness.
    void reverse() {
        const int tones = m_params.tones;
        const int levels = m_params.levels;
        const int fine = levels - 1;
        const double darkest = m_targets.back();
        Canvas& top = m_canvas[static_cast<std::size_t>(fine)];
        top.set_target(darkest);
        // Cross strokes join once the main direction alone covers the last tone without them,
        // so the lighter subsets can be drawn from main-direction strokes only.
        const int cs = m_style.cross_start_tone;
        const double cross_from =
            cs < 0 ? 2.0 : (cs == 0 ? 0.0 : m_targets[static_cast<std::size_t>(cs - 1)]);
        while (top.tone() < darkest - STOP_EPS) {
            make_pool(top.tone() >= cross_from);
            const int best = select(m_candidates, fine, fine, darkest);
            if (best < 0) {
                break;
            }
            accept(m_candidates[static_cast<std::size_t>(best)], fine, fine);
            report(0.6 * top.tone() / darkest);
        }
        std::vector<std::uint32_t> all(m_strokes.size());
        std::iota(all.begin(), all.end(), 0u);
        int done = 0;
        for (int l = fine; l >= 0; --l) {
            Canvas& c = m_canvas[static_cast<std::size_t>(l)];
            c.clear();
            std::vector<std::uint8_t> chosen(m_strokes.size(), 0);
            std::vector<std::uint32_t> selected;
            for (int t = 0; t < tones; ++t) {
                c.set_target(m_targets[static_cast<std::size_t>(t)]);
                const auto& source = l == fine ? all : m_sets[index(t, l + 1)];
                std::vector<std::uint32_t> pool;
                for (std::uint32_t id : source) {
                    if (chosen[id] == 0 && (m_strokes[id].family == 0 || cross_allowed(t))) {
                        pool.push_back(id);
                    }
                }
                extract(c, l, m_targets[static_cast<std::size_t>(t)], pool, chosen, selected);
                auto set = selected;
                std::sort(set.begin(), set.end());
                m_paper[index(t, l)] = render(set, l);
                m_sets[index(t, l)] = std::move(set);
                report(0.6 + 0.4 * (++done) / (tones * levels));
            }
        }
    }

    // Lazy greedy selection from `pool` until the canvas reaches the target. The fitness of a
    // stroke only falls as ink is added (deficits shrink, overlap grows), so a stale score is an
    // upper bound and the first re-scored stroke still ahead of the queue is the true best.
    void extract(Canvas& c, int level, double target, const std::vector<std::uint32_t>& pool,
                 std::vector<std::uint8_t>& chosen, std::vector<std::uint32_t>& selected) {
        std::vector<Stroke> strokes;
        strokes.reserve(pool.size());
        for (std::uint32_t id : pool) {
            strokes.push_back(m_strokes[id]);
        }
        m_scores.assign(pool.size(), Score{});
        m_pool.run(static_cast<int>(pool.size()), [&](int worker, int begin, int end) {
            for (int i = begin; i < end; ++i) {
                m_scores[static_cast<std::size_t>(i)] =
                    evaluate(strokes[static_cast<std::size_t>(i)], level, level, target, worker);
            }
        });
        struct Entry {
            double fitness;
            std::uint32_t id;
        };
        auto worse = [](const Entry& a, const Entry& b) {
            return better(b.fitness, b.id, a.fitness, a.id);
        };
        // One queue per family; in cross tones the picks alternate between them as the
        // forward order's pools do, else ink-on-ink would always favour the main direction.
        using Queue = std::priority_queue<Entry, std::vector<Entry>, decltype(worse)>;
        Queue queues[2] = {Queue(worse), Queue(worse)};
        for (std::size_t i = 0; i < pool.size(); ++i) {
            if (m_scores[i].ok) {
                queues[m_strokes[pool[i]].family].push({m_scores[i].fitness, pool[i]});
            }
        }
        std::uint32_t turn = 0;
        while (c.tone() < target - STOP_EPS && (!queues[0].empty() || !queues[1].empty())) {
            std::uint32_t f = turn & 1u;
            if (queues[f].empty()) {
                f ^= 1u;
            }
            Queue& queue = queues[f];
            const Entry e = queue.top();
            queue.pop();
            const Score s = evaluate(m_strokes[e.id], level, level, target, 0);
            if (!s.ok) {
                continue;
            }
            if (queue.empty() || !better(queue.top().fitness, queue.top().id, s.fitness, e.id)) {
                c.add(m_strokes[e.id]);
                chosen[e.id] = 1;
                selected.push_back(e.id);
                ++turn;
            } else {
                queue.push({s.fitness, e.id});
            }
        }
    }

    // Paper brightness of a stroke set composited in id order; the same order for every image
    // makes a subset's product bitwise >= a superset's, so nesting survives rounding.
    std::vector<float> render(const std::vector<std::uint32_t>& ids, int level) const {
        const int size = m_sizes[static_cast<std::size_t>(level)];
        std::vector<float> paper(static_cast<std::size_t>(size) * static_cast<std::size_t>(size),
                                 1.0f);
        for (std::uint32_t id : ids) {
            for_each_pixel(m_strokes[id], size,
                           [&](std::uint32_t i, float a) { paper[i] *= 1.0f - a; });
        }
        return paper;
    }

    TamParams m_params;
    StyleParams m_style;
    ThreadPool m_pool;
    Rng m_rng;
    std::vector<double> m_targets;
    std::vector<int> m_sizes;
    std::vector<Canvas> m_canvas;
    std::vector<std::vector<Covered>> m_scratch;
    std::vector<Stroke> m_candidates;
    std::uint64_t m_pools = 0;
    std::vector<std::uint32_t> m_cells;
    std::vector<Score> m_scores;
    std::vector<Stroke> m_strokes;
    std::vector<int> m_birth;
    std::vector<std::vector<std::uint32_t>> m_sets;
    std::vector<std::vector<float>> m_paper;
};

} // namespace

std::vector<double> default_targets(int tones) {
    std::vector<double> t;
    for (int i = 0; i < tones; ++i) {
        t.push_back(0.8 * (i + 1) / tones);
    }
    return t;
}

int level_size(const TamParams& params, int level) {
    return params.size >> (params.levels - 1 - level);
}

Result<void> validate(const TamParams& p) {
    auto bad = [](std::string what) {
        return ink::error(ErrorKind::InvalidInput, std::move(what));
    };
    if (p.tones < 1 || p.tones > 32) {
        return bad("tones must be in 1..32, got " + std::to_string(p.tones));
    }
    if (p.size < 8 || p.size > 1024 || (p.size & (p.size - 1)) != 0) {
        return bad("size must be a power of two in 8..1024, got " + std::to_string(p.size));
    }
    // levels - 1 < 31 first: a shift by the int's width or more is undefined (x86 takes it
    // modulo 32, so 99 levels of 256 px once passed and aborted in the canvas).
    if (p.levels < 1 || p.levels > 31 || (p.size >> (p.levels - 1)) < 8) {
        return bad("levels must be >= 1 with a coarsest level of at least 8 px (size " +
                   std::to_string(p.size) + " allows " +
                   std::to_string(std::countr_zero(static_cast<unsigned>(p.size)) - 2) + "), got " +
                   std::to_string(p.levels));
    }
    if (p.candidates < 1 || p.candidates > 100000) {
        return bad("candidates must be in 1..100000, got " + std::to_string(p.candidates));
    }
    if (!p.targets.empty()) {
        if (static_cast<int>(p.targets.size()) != p.tones) {
            return bad("targets: expected one per tone (" + std::to_string(p.tones) + "), got " +
                       std::to_string(p.targets.size()));
        }
        for (std::size_t i = 0; i < p.targets.size(); ++i) {
            if (!(p.targets[i] > 0.0 && p.targets[i] < 1.0) ||
                (i > 0 && !(p.targets[i] > p.targets[i - 1]))) {
                return bad("targets must increase strictly within (0, 1); targets[" +
                           std::to_string(i) + "] = " + std::to_string(p.targets[i]));
            }
        }
    }
    const StyleParams s = p.style_params ? *p.style_params : style_params(p.style, p.tones);
    if (!(s.length_min >= 0.0 && s.length_min <= s.length_max && s.length_max <= 0.8)) {
        return bad("style: stroke lengths must satisfy 0 <= min <= max <= 0.8");
    }
    if (!(s.width_min > 0.0 && s.width_min <= s.width_max) ||
        !(s.ink_min > 0.0 && s.ink_min <= s.ink_max && s.ink_max <= 1.0) ||
        !(s.taper_max >= 0.0 && s.taper_max < 1.0)) {
        return bad("style: widths, ink and taper out of range");
    }
    return {};
}

Result<Tam> generate_tam(const TamParams& params) {
    INK_TRY(validate(params));
    Generator generator(params);
    return generator.run();
}

} // namespace ink::tam
