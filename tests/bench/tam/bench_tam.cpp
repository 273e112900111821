// bench-tam: TAM generation. BM_DefaultTam is the acceptance figure (the default TAM: hatch,
// forward, 6 tones x 4 levels, 256 px finest, 1000 candidates); the run fails (exit 1) when its
// mean time is over the 2 s budget. BM_Compare/* generate seeds 1, 2 and 3 per iteration to
// compare orders, styles and the no-pyramid variant. Counters: uniformity (mean 8x8-block
// standard deviation over all images and seeds), max_tone_error, strokes (per TAM).
#include <ink/tam/tam.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using ink::tam::Order;
using ink::tam::Style;

constexpr double BUDGET_S = 2.0;

void BM_DefaultTam(benchmark::State& state) {
    const ink::tam::TamParams params; // the defaults are the default TAM
    double uniformity = 0.0;
    double error = 0.0;
    double strokes = 0.0;
    for (auto _ : state) {
        auto tam = ink::tam::generate_tam(params);
        if (!tam) {
            state.SkipWithError(tam.error().message.c_str());
            return;
        }
        uniformity = tam->mean_uniformity();
        error = tam->max_tone_error();
        strokes = static_cast<double>(tam->strokes.size());
        benchmark::DoNotOptimize(tam->images.data());
    }
    state.counters["uniformity"] = uniformity;
    state.counters["max_tone_error"] = error;
    state.counters["strokes"] = strokes;
}

void BM_Compare(benchmark::State& state, Style style, Order order, bool pyramid) {
    ink::tam::TamParams params;
    params.style = style;
    params.order = order;
    params.pyramid = pyramid;
    double uniformity = 0.0;
    double error = 0.0;
    double strokes = 0.0;
    for (auto _ : state) {
        uniformity = 0.0;
        error = 0.0;
        strokes = 0.0;
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            params.seed = seed;
            auto tam = ink::tam::generate_tam(params);
            if (!tam) {
                state.SkipWithError(tam.error().message.c_str());
                return;
            }
            uniformity += tam->mean_uniformity() / 3.0;
            error = std::max(error, tam->max_tone_error());
            strokes += static_cast<double>(tam->strokes.size()) / 3.0;
        }
    }
    state.counters["uniformity"] = uniformity;
    state.counters["max_tone_error"] = error;
    state.counters["strokes"] = strokes;
}

// Console output as usual, plus the mean time of BM_DefaultTam for the budget check.
class BudgetReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.run_type == Run::RT_Iteration && !run.error_occurred &&
                run.benchmark_name().rfind("BM_DefaultTam", 0) == 0 && run.iterations > 0) {
                m_seconds = run.real_accumulated_time / static_cast<double>(run.iterations);
                m_seen = true;
            }
        }
        ConsoleReporter::ReportRuns(runs);
    }
    [[nodiscard]] bool over_budget() const { return m_seen && m_seconds > BUDGET_S; }
    [[nodiscard]] double seconds() const { return m_seconds; }

  private:
    double m_seconds = 0.0;
    bool m_seen = false;
};

} // namespace

BENCHMARK(BM_DefaultTam)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

#define INK_COMPARE(name, style, order, pyramid)                                                   \
    BENCHMARK_CAPTURE(BM_Compare, name, style, order, pyramid)                                     \
        ->Unit(benchmark::kMillisecond)                                                            \
        ->UseRealTime()                                                                            \
        ->Iterations(1)
INK_COMPARE(hatch_forward, Style::Hatch, Order::Forward, true);
INK_COMPARE(hatch_reverse, Style::Hatch, Order::Reverse, true);
INK_COMPARE(hatch_forward_no_pyramid, Style::Hatch, Order::Forward, false);
INK_COMPARE(hatch_reverse_no_pyramid, Style::Hatch, Order::Reverse, false);
INK_COMPARE(crosshatch_forward, Style::Crosshatch, Order::Forward, true);
INK_COMPARE(crosshatch_reverse, Style::Crosshatch, Order::Reverse, true);
INK_COMPARE(crosshatch_forward_no_pyramid, Style::Crosshatch, Order::Forward, false);
INK_COMPARE(stipple_forward, Style::Stipple, Order::Forward, true);
INK_COMPARE(stipple_reverse, Style::Stipple, Order::Reverse, true);
INK_COMPARE(stipple_forward_no_pyramid, Style::Stipple, Order::Forward, false);
INK_COMPARE(splotch_forward, Style::Splotch, Order::Forward, true);
INK_COMPARE(splotch_reverse, Style::Splotch, Order::Reverse, true);
INK_COMPARE(splotch_forward_no_pyramid, Style::Splotch, Order::Forward, false);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 2;
    }
    BudgetReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    if (reporter.over_budget()) {
        std::fprintf(stderr, "bench-tam: BM_DefaultTam took %.3f s, over the %.1f s budget\n",
                     reporter.seconds(), BUDGET_S);
        return 1;
    }
    return 0;
}
