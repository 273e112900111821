// bench-styles: one 1280x720 frame of the demo level (assets/levels/demo.json) per registered
// style, every object switched to it, through the App as inkwell-capture runs it. Real time is
// the frame as users see it; CPU time is the whole process's (lavapipe's worker threads
// included), which a loaded machine disturbs less. Compare styles as ratios to plain within one
// run; --benchmark_enable_random_interleaving=true interleaves their repetitions.
#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/styles/builtin.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace ink;

struct Bench {
    std::unique_ptr<app::App> app;
    std::vector<ecs::Entity> renderables;
};

Bench* bench() {
    static std::unique_ptr<Bench> b = [] {
        auto out = std::make_unique<Bench>();
        app::AppOptions options;
        options.size = {1280, 720};
        auto created = app::App::create(options);
        if (!created) {
            std::fprintf(stderr, "bench-styles: %s\n", created.error().message.c_str());
            return std::unique_ptr<Bench>();
        }
        out->app = std::move(*created);
        out->app->add_plugin(styles::BuiltinStyles{});
        auto level = app::load_scene_file(*out->app, app::default_level_path());
        if (!level) {
            std::fprintf(stderr, "bench-styles: %s\n", level.error().message.c_str());
            return std::unique_ptr<Bench>();
        }
        out->app->world().view<const scene::Renderable>().each(
            [&](ecs::Entity e, const scene::Renderable&) { out->renderables.push_back(e); });
        if (!out->app->prepare()) {
            return std::unique_ptr<Bench>();
        }
        return out;
    }();
    return b.get();
}

void style_frame(benchmark::State& state, const std::string& style) {
    Bench* b = bench();
    if (b == nullptr) {
        state.SkipWithError("no Vulkan device or the demo level failed to load");
        return;
    }
    const auto id = b->app->styles().id_named(style);
    if (!id) {
        state.SkipWithError("style not registered");
        return;
    }
    for (const ecs::Entity e : b->renderables) {
        b->app->world().emplace_or_replace<scene::Style>(e, scene::Style{*id});
    }
    for (int i = 0; i < 5; ++i) { // warm-up: the new pipelines' first use, caches
        (void)b->app->frame();
    }
    for (auto _ : state) {
        if (!b->app->frame()) {
            state.SkipWithError("frame failed");
            return;
        }
    }
    b->app->device().wait_idle();
}

const bool registered = [] {
    for (const char* style : {"plain", "cel-hsl", "hatch", "combined"}) {
        benchmark::RegisterBenchmark(
            (std::string("demo_1280x720/") + style).c_str(),
            [s = std::string(style)](benchmark::State& state) { style_frame(state, s); })
            ->Unit(benchmark::kMillisecond)
            ->MeasureProcessCPUTime()
            ->UseRealTime();
    }
    return true;
}();

} // namespace

BENCHMARK_MAIN();
