// bench-assets: load_gltf() time and peak heap on the largest models of ../shared/corpus/:
// FlightHelmet (most bytes: .bin + 15 PNGs, 5 decoded), Sponza LOD4 (most triangles, no
// normals: generated), the Stanford bunny (dense single mesh) and DamagedHelmet (a 2K base colour
// JPEG in a GLB), against tinygltf alone as the in-process baseline. Peak heap is measured by
// counting operator new across the process, tinygltf and OpenImageIO included (libpng's and
// libjpeg's own malloc calls are not counted).
#include <ink/assets/gltf_loader.hpp>
#include <ink/core/log.hpp>

#include <benchmark/benchmark.h>
#include <tiny_gltf.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <malloc.h>
#include <new>
#include <string>
#include <sys/resource.h>

namespace {

std::atomic<std::size_t> g_current{0};
std::atomic<std::size_t> g_peak{0};

void* counted_alloc(std::size_t size) {
    void* p = std::malloc(size == 0 ? 1 : size);
    if (p == nullptr) {
        throw std::bad_alloc();
    }
    const std::size_t now = g_current += malloc_usable_size(p);
    std::size_t peak = g_peak.load(std::memory_order_relaxed);
    while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
    }
    return p;
}

void counted_free(void* p) {
    if (p != nullptr) {
        g_current -= malloc_usable_size(p);
        std::free(p);
    }
}

namespace fs = std::filesystem;

fs::path corpus() {
    if (const char* env = std::getenv("INK_CORPUS_DIR")) {
        return env;
    }
    return fs::path(INK_SOURCE_DIR) / ".." / "shared" / "corpus";
}

bool no_images(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
    return true;
}

// Baseline: tinygltf alone (its default callbacks, images not decoded), no Inkwell checks,
// no mesh processing. The ratio to it is what validation and conversion cost.
void tinygltf_only(benchmark::State& state, const std::string& relative) {
    const fs::path file = corpus() / "models" / relative;
    if (!fs::exists(file)) {
        state.SkipWithError(("no " + file.string()).c_str());
        return;
    }
    std::size_t peak = 0;
    for (auto _ : state) {
        const std::size_t base = g_current.load();
        g_peak = base;
        tinygltf::TinyGLTF loader;
        loader.SetImageLoader(&no_images, nullptr);
        tinygltf::Model model;
        std::string err;
        std::string warn;
        const bool ok = file.extension() == ".glb"
                            ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                            : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
        peak = std::max(peak, g_peak.load() - base);
        if (!ok) {
            state.SkipWithError(err.c_str());
            return;
        }
        benchmark::DoNotOptimize(model.buffers.data());
    }
    state.counters["peak_heap_MiB"] = static_cast<double>(peak) / (1 << 20);
}

void load(benchmark::State& state, const std::string& relative, bool decode_images) {
    ink::log::set_level(ink::log::Level::Error);
    const fs::path file = corpus() / "models" / relative;
    if (!fs::exists(file)) {
        state.SkipWithError(("no " + file.string()).c_str());
        return;
    }
    ink::assets::LoadOptions options;
    options.decode_images = decode_images;
    std::size_t peak = 0;
    std::size_t triangles = 0;
    std::size_t image_bytes = 0;
    for (auto _ : state) {
        const std::size_t base = g_current.load();
        g_peak = base;
        ink::Result<ink::assets::Model> model = ink::assets::load_gltf(file, options);
        peak = std::max(peak, g_peak.load() - base);
        if (!model) {
            state.SkipWithError(model.error().message.c_str());
            return;
        }
        triangles = model->triangle_count;
        image_bytes = 0;
        for (const auto& image : model->images) {
            image_bytes += image.rgba.size();
        }
        benchmark::DoNotOptimize(model->meshes.data());
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["triangles"] = static_cast<double>(triangles);
    state.counters["peak_heap_MiB"] = static_cast<double>(peak) / (1 << 20);
    state.counters["decoded_image_MiB"] = static_cast<double>(image_bytes) / (1 << 20);
    state.counters["process_max_rss_MiB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
    state.counters["triangles_per_s"] = benchmark::Counter(
        static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

void* operator new(std::size_t size) {
    return counted_alloc(size);
}
void* operator new[](std::size_t size) {
    return counted_alloc(size);
}
void operator delete(void* p) noexcept {
    counted_free(p);
}
void operator delete[](void* p) noexcept {
    counted_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    counted_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    counted_free(p);
}

constexpr const char* FLIGHT_HELMET = "FlightHelmet/FlightHelmet.gltf";
constexpr const char* SPONZA = "levels/Sponza-geometry/sponza_s_lod4.glb";

BENCHMARK_CAPTURE(tinygltf_only, flight_helmet, FLIGHT_HELMET)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, flight_helmet_no_images, FLIGHT_HELMET, false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, flight_helmet, FLIGHT_HELMET, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(tinygltf_only, sponza_lod4, SPONZA)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, sponza_lod4, SPONZA, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, bunny, "bunny/bunny.glb", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, damaged_helmet, "DamagedHelmet/DamagedHelmet.glb", true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(load, sibenik, "levels/Sibenik/sibenik.glb", true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
