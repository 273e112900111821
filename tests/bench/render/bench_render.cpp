// bench-render: cost of one lit 1280x720 frame on the current device (lavapipe here) for a
// scene of ~100k triangles, and the page faults per frame (glibc malloc tuning on vs off:
// run once as is and once with INK_MALLOC_TUNING=0; tuning must happen before the instance).
// outline:0 is the plain frame; outline:1..3 the same frame with every object's hull, edges or
// both (docs/perf.md takes their ratios to outline:0 of the same run).
#include "bench_floor.hpp"

#include <ink/core/malloc_tuning.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/presenter.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/procedural.hpp>
#include <ink/render/renderer.hpp>
#include <ink/render/style_system.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/styles/outline.hpp>
#include <ink/tools/image_file.hpp>

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sys/resource.h>
#include <vector>

namespace {

using namespace ink;

long minor_faults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

// CPU seconds used by the whole process (lavapipe's rasteriser threads included): the work a
// frame costs, less sensitive than wall time to other jobs sharing the machine.
double process_cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
}

struct Scene {
    std::unique_ptr<gpu::Device> device;
    std::unique_ptr<render::StyleLibrary> styles;
    std::unique_ptr<render::Renderer> renderer;
    std::unique_ptr<gpu::OffscreenPresenter> presenter;
    render::FrameScene frame; ///< draws, lights and view
    std::uint64_t triangles = 0;
};

// What the objects ask for (scene::Outline as the style system writes it into ObjectData).
enum class Outlines { None, Hull, Edges, Both };

std::unique_ptr<Scene> make_scene(std::uint32_t width, std::uint32_t height,
                                  Outlines outlines = Outlines::None) {
    auto s = std::make_unique<Scene>();
    auto device = gpu::Device::create({});
    if (!device) {
        std::fprintf(stderr, "bench-render: %s\n", device.error().message.c_str());
        return nullptr;
    }
    s->device = std::move(*device);
    s->styles = std::make_unique<render::StyleLibrary>();
    if (!styles::add_builtin_styles(*s->styles)) {
        return nullptr;
    }
    s->renderer = std::make_unique<render::Renderer>(*s->device, *s->styles);
    styles::add_outline_passes(*s->renderer);
    // 5 x 5 grid alternating spheres and tori: ~100k triangles.
    const scene::MeshData sphere = render::make_sphere(0.8f, 64, 32);
    const scene::MeshData torus = render::make_torus(0.7f, 0.25f, 64, 32);
    auto sphere_h = s->renderer->add_mesh(sphere);
    auto torus_h = s->renderer->add_mesh(torus);
    if (!sphere_h || !torus_h || !s->renderer->finish_uploads()) {
        return nullptr;
    }
    for (int z = 0; z < 5; ++z) {
        for (int x = 0; x < 5; ++x) {
            const bool is_sphere = (x + z) % 2 == 0;
            render::ObjectData obj;
            obj.model =
                glm::translate(glm::mat4(1.0f), glm::vec3((x - 2) * 2.2f, 0.0f, (z - 2) * 2.2f));
            obj.normal_matrix = glm::inverseTranspose(obj.model);
            obj.base_color = glm::vec4(0.3f + 0.15f * x, 0.5f, 0.9f - 0.15f * z, 1.0f);
            const std::uint32_t flags[] = {0u, render::OUTLINE_HULL, render::OUTLINE_EDGES,
                                           render::OUTLINE_HULL | render::OUTLINE_EDGES};
            obj.ids = {static_cast<std::uint32_t>(z * 5 + x + 1), 0u, 0u,
                       flags[static_cast<int>(outlines)]};
            obj.outline = {0.0f, 0.0f, 0.0f, 2.0f};
            render::DrawItem item;
            item.mesh = is_sphere ? *sphere_h : *torus_h;
            item.material = s->renderer->default_material();
            item.object = s->frame.draws.add_object(obj);
            s->frame.draws.items.push_back(item);
            s->triangles += (is_sphere ? sphere.indices.size() : torus.indices.size()) / 3;
        }
    }
    s->frame.draws.sort();
    render::GpuLight key;
    key.position = {-6.0f, 8.0f, 8.0f, 1.0f};
    key.diffuse = {1.0f, 0.95f, 0.9f, 10000.0f};
    key.specular = {0.4f, 0.4f, 0.4f, 0.0f};
    key.ambient = {0.05f, 0.05f, 0.06f, 1.0f};
    s->frame.lights = {key};
    // As the style system keys an App's draws: on the frame's light layout (the pipelines that
    // unroll the light loop), not LIGHTS_ANY.
    const std::uint32_t lights = render::light_layout(s->frame.lights);
    for (render::DrawItem& item : s->frame.draws.items) {
        item.key.lights = lights;
    }
    s->frame.view = render::frame_bounds({-6, -1, -6}, {6, 1, 6},
                                         static_cast<float>(width) / static_cast<float>(height));
    // Every layout the pass list may plan, as App::prepare prewarms them.
    std::vector<render::PipelineKey> keys;
    render::PipelineKey base;
    base.lights = lights;
    keys.push_back(base);
    for (const std::uint8_t targets : s->renderer->scene_target_layouts()) {
        render::PipelineKey k = base;
        k.targets = targets;
        keys.push_back(k);
    }
    if (!s->styles->prewarm(*s->device, keys) || !s->renderer->prepare(gpu::Format::RGBA8Unorm)) {
        return nullptr;
    }
    s->styles->freeze();
    s->presenter =
        std::make_unique<gpu::OffscreenPresenter>(*s->device, gpu::Extent{width, height});
    return s;
}

bool frame(Scene& s) {
    auto cmd = s.device->begin_frame();
    if (!cmd) {
        return false;
    }
    auto target = s.presenter->acquire();
    // As render_prepare does every frame: plan, then record.
    if (!s.renderer->plan_frame(s.frame) || !s.renderer->record(**cmd, s.frame, (*target)->image)) {
        return false;
    }
    return s.presenter->present().ok();
}

// One frame with every object asking for the outline state.range(0) names (Outlines), so the
// outline variants run in the same process as the plain frame they are compared with.
void lit_frame_1280x720(benchmark::State& state) {
    const auto outlines = static_cast<Outlines>(state.range(0));
    auto scene = make_scene(1280, 720, outlines);
    if (!scene) {
        state.SkipWithError("no Vulkan device or scene setup failed");
        return;
    }
    for (int i = 0; i < 5; ++i) { // warm-up: caches, first-use allocations
        frame(*scene);
    }
    const long faults_before = minor_faults();
    const double cpu_before = process_cpu_seconds();
    for (auto _ : state) {
        if (!frame(*scene)) {
            state.SkipWithError("frame failed");
            break;
        }
    }
    scene->device->wait_idle();
    const long faults = minor_faults() - faults_before;
    state.counters["cpu_ms_per_frame"] =
        (process_cpu_seconds() - cpu_before) * 1000.0 / static_cast<double>(state.iterations());
    state.counters["triangles"] = static_cast<double>(scene->triangles);
    state.counters["page_faults_per_frame"] =
        static_cast<double>(faults) / static_cast<double>(state.iterations());
    state.counters["malloc_tuned"] = malloc_tuned() ? 1.0 : 0.0;
    state.SetItemsProcessed(state.iterations());
    const char* labels[] = {"plain", "plain+hull", "plain+edges", "plain+both"};
    state.SetLabel(labels[static_cast<int>(outlines)]);
}
BENCHMARK(lit_frame_1280x720)
    ->ArgName("outline")
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

// The floor's mesh case through the App, per style: args width, height, style index (0 plain,
// 1 cel-rgb, 2 cel-hsl, 3 cel-bands).
void floor_mesh(benchmark::State& state) {
    static const char* const STYLES[] = {"plain", "cel-rgb", "cel-hsl", "cel-bands"};
    const char* style = STYLES[state.range(2)];
    auto app = bench::make_floor_app(static_cast<std::uint32_t>(state.range(0)),
                                     static_cast<std::uint32_t>(state.range(1)), style);
    if (!app) {
        state.SkipWithError(app.error().message.c_str());
        return;
    }
    for (int i = 0; i < 10; ++i) { // warm-up, as the floor's
        if (!bench::floor_frame(**app)) {
            state.SkipWithError("frame failed");
            return;
        }
    }
    for (auto _ : state) {
        if (!bench::floor_frame(**app)) {
            state.SkipWithError("frame failed");
            break;
        }
    }
    // INK_BENCH_DUMP=DIR writes the last frame, to compare with the floor's --dump.
    if (const char* dir = std::getenv("INK_BENCH_DUMP")) {
        (*app)->offscreen()->request_readback();
        (void)bench::floor_frame(**app);
        if (auto image = (*app)->offscreen()->take_readback()) {
            (void)tools::write_image_file(std::string(dir) + "/floor_mesh_" +
                                              std::to_string(state.range(0)) + "_" + style + ".png",
                                          *image);
        }
    }
    state.SetLabel(style);
    state.counters["triangles"] = 99840;
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(floor_mesh)
    ->ArgsProduct({{1280}, {720}, {0, 1, 2, 3}})
    ->ArgsProduct({{640}, {360}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

} // namespace

int main(int argc, char** argv) {
    ink::tune_malloc(); // before any Vulkan instance; INK_MALLOC_TUNING=0 turns it off
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
