#include "capture_run.hpp"

#include "camera_path.hpp"
#include "statistics.hpp"

#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/core/malloc_tuning.hpp>
#include <ink/render/camera.hpp>
#include <ink/scene/components.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/timing/frame_summary.hpp>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <unordered_map>

namespace ink::capture {
namespace {

// What the capture's Update system needs each frame; outlives the App that calls the system.
struct PathState {
    CameraPath path;
    ecs::Entity camera;
    std::uint32_t frame = 0;
};

// Sets every renderable's style; the level's parameter components (shades, bands, thresholds)
// stay, so each style renders with the level's parameters.
void apply_style(ecs::World& world, const std::vector<ecs::Entity>& renderables,
                 scene::StyleId style) {
    for (const ecs::Entity e : renderables) {
        world.emplace_or_replace<scene::Style>(e, scene::Style{style});
    }
}

// World bounds of every renderable (after transform propagation).
std::pair<glm::vec3, glm::vec3> scene_bounds(app::App& app,
                                             const std::vector<ecs::Entity>& renderables) {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    ecs::World& world = app.world();
    for (const ecs::Entity e : renderables) {
        const auto& mesh = app.renderer().mesh(world.get<scene::Renderable>(e).mesh);
        const glm::mat4& m = world.get<scene::WorldTransform>(e).matrix;
        for (int c = 0; c < 8; ++c) {
            const glm::vec3 corner((c & 1) ? mesh.bounds_max.x : mesh.bounds_min.x,
                                   (c & 2) ? mesh.bounds_max.y : mesh.bounds_min.y,
                                   (c & 4) ? mesh.bounds_max.z : mesh.bounds_min.z);
            const glm::vec3 w(m * glm::vec4(corner, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
    if (renderables.empty()) {
        return {glm::vec3(-1.0f), glm::vec3(1.0f)};
    }
    return {lo, hi};
}

// A camera for a level without one: looking at the bounds' centre from above and in front,
// far enough that the bounding sphere fits the default field of view.
ecs::Entity place_camera(app::App& app, const std::vector<ecs::Entity>& renderables, glm::vec3& eye,
                         glm::vec3& target) {
    const auto [lo, hi] = scene_bounds(app, renderables);
    target = (lo + hi) * 0.5f;
    const scene::Camera camera;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    const float distance = radius / std::sin(camera.yfov * 0.5f) * 1.1f;
    eye = target - glm::normalize(glm::vec3(-0.5f, -0.45f, -1.0f)) * distance;
    ecs::World& world = app.world();
    const ecs::Entity e = world.create();
    const glm::mat4 m = render::look_at_world(eye, target);
    scene::Transform t;
    t.translation = eye;
    t.rotation = glm::quat_cast(glm::mat3(m));
    world.emplace<scene::Name>(e, scene::Name{"capture camera"});
    world.emplace<scene::Transform>(e, t);
    world.emplace<scene::WorldTransform>(e);
    world.emplace<scene::Camera>(e, camera);
    return e;
}

std::int64_t median_of(const std::vector<FrameRecord>& frames, std::size_t first) {
    std::vector<std::int64_t> v;
    for (std::size_t i = first; i < frames.size(); ++i) {
        v.push_back(frames[i].cpu_ns);
    }
    if (v.empty()) {
        return 0;
    }
    std::sort(v.begin(), v.end());
    return v[timing::nearest_rank(v.size(), 50.0) - 1];
}

} // namespace

Result<CaptureResult> run_capture(const Options& opt, const std::vector<std::string>& styles,
                                  Progress& progress, const std::atomic<bool>& stop,
                                  const Plugins& plugins) {
    CaptureResult result;
    result.options = opt;
    result.styles = styles;
    result.drain_frames = gpu::FRAMES_IN_FLIGHT;
    PathState state; // before the App: the App's schedule holds a reference to it

    app::AppOptions app_options;
    app_options.title = "inkwell-capture";
    app_options.windowed = false;
    app_options.size = {opt.width, opt.height};
    app_options.validate = opt.validate;
    app_options.device = opt.device;
    auto created = app::App::create(app_options);
    if (!created) {
        return created.error();
    }
    app::App& app = **created;
    result.malloc_tuned = malloc_tuned();
    const gpu::DeviceInfo info = app.device().info();
    result.device = {info.name, info.driver, info.api_version, info.cpu, info.timestamps};

    if (plugins) {
        plugins(app);
    }
    std::vector<scene::StyleId> models;
    for (const std::string& name : styles) {
        const auto id = app.styles().id_named(name);
        if (!id) {
            return error(ErrorKind::InvalidInput,
                         "--styles: unknown style '" + name +
                             "' (registered: " + app.styles().name_list("|") + ")");
        }
        models.push_back(*id);
    }

    const std::filesystem::path scene_path =
        opt.scene.empty() ? app::default_level_path() : std::filesystem::path(opt.scene);
    auto level = app::load_scene_file(app, scene_path);
    if (!level) {
        return level.error();
    }
    ecs::World& world = app.world();
    std::vector<ecs::Entity> renderables;
    world.view<const scene::Renderable>().each([&](ecs::Entity e, const scene::Renderable& r) {
        if (r.mesh.valid()) {
            renderables.push_back(e);
        }
    });
    // The orbit moves the camera's own Transform in world space, so it takes the scene's camera
    // only when that has no parent (level files); a glTF camera inside the node tree is switched
    // off and the capture places its own.
    std::optional<ecs::Entity> camera;
    world.view<scene::Camera>().each([&](ecs::Entity e, scene::Camera& c) {
        if (!camera && c.active && !world.has<scene::Parent>(e)) {
            camera = e;
        } else {
            c.active = false;
        }
    });
    result.scene = {scene_path.string(), level->name, level->triangles, renderables.size()};

    // The camera moves and the scene time is pinned from the path frame alone, so frame i looks
    // the same for every style, round and run (styles may animate with time).
    app.schedule().add_system(ecs::Stage::Update, "capture_path", [&state](ecs::World& w) {
        w.patch<scene::Transform>(state.camera) = camera_transform(state.path, state.frame);
        w.resource<app::Time>().elapsed_seconds = static_cast<double>(state.frame) / 60.0;
    });
    apply_style(world, renderables, models.front());
    INK_TRY(app.prepare());

    glm::vec3 eye(0.0f);
    glm::vec3 target(0.0f);
    if (camera) {
        eye = world.get<scene::Transform>(*camera).translation;
        target = level->camera_target;
    } else {
        camera = place_camera(app, renderables, eye, target);
    }
    state.camera = *camera;
    state.path = make_orbit(eye, target, static_cast<std::uint32_t>(opt.frames), opt.seed);
    state.path.from_level = level->has_camera;
    result.path = state.path;

    const render::FrameProfiler& profiler = app.profiler();
    // Timed passes as renderer pass indices, to see which ran (the rest are reported as unused).
    const std::vector<std::string> renderer_passes = app.renderer().pass_names();
    std::vector<std::size_t> pass_index;
    for (const std::string& name : profiler.pass_names()) {
        const auto it = std::find(renderer_passes.begin(), renderer_passes.end(), name);
        pass_index.push_back(static_cast<std::size_t>(it - renderer_passes.begin()));
    }
    std::vector<bool> pass_ran(pass_index.size(), false);
    std::unordered_map<std::uint64_t, std::size_t> waiting; // serial -> index in result.frames
    std::optional<std::uint64_t> last_sample;

    const auto frames = static_cast<std::uint32_t>(opt.frames);
    const auto warmup = static_cast<std::uint32_t>(opt.warmup);
    const auto rounds = static_cast<std::uint32_t>(opt.rounds);
    ProgressState ps;
    ps.rounds = rounds;
    ps.total = std::uint64_t{rounds} * styles.size() * (warmup + frames + result.drain_frames);
    result.screenshots.resize(styles.size());
    result.pipelines_at_start = app.device().pipelines_created();

    // One frame on path frame `path_frame`; `record` adds it to the measured frames.
    auto one_frame = [&](std::uint32_t path_frame, const FrameRecord* record) -> Result<void> {
        if (stop.load()) {
            return error(ErrorKind::Internal, "interrupted");
        }
        state.frame = path_frame;
        auto more = app.frame();
        if (!more) {
            return more.error();
        }
        // Each begin_frame resolves at most one older frame, so checking after every frame
        // sees every GPU sample; a frame whose sample never comes stays "unavailable".
        if (const auto& sample = profiler.last_gpu_sample();
            sample && sample->serial != last_sample) {
            last_sample = sample->serial;
            if (const auto it = waiting.find(sample->serial); it != waiting.end()) {
                FrameRecord& f = result.frames[it->second];
                f.gpu_valid = true;
                f.gpu_ns = sample->pass_ns;
                waiting.erase(it);
            }
        }
        if (record != nullptr) {
            FrameRecord f = *record;
            f.serial = profiler.current_serial().value_or(0);
            f.cpu_ns = profiler.cpu().last_ns();
            f.draws = app.renderer().scene_stats().draws;
            f.pipeline_binds = app.renderer().scene_stats().pipeline_binds;
            const auto stamps = app.renderer().pass_timestamps();
            for (std::size_t p = 0; p < pass_index.size(); ++p) {
                pass_ran[p] = pass_ran[p] || (pass_index[p] < stamps.size() &&
                                              stamps[pass_index[p]] != UINT32_MAX);
            }
            waiting[f.serial] = result.frames.size();
            result.frames.push_back(std::move(f));
        }
        ++ps.done;
        ++ps.frame;
        ++result.frames_rendered;
        progress.frame(ps);
        return {};
    };

    for (std::uint32_t r = 0; r < rounds; ++r) {
        for (std::uint32_t s = 0; s < styles.size(); ++s) {
            apply_style(world, renderables, models[s]);
            ps.style = styles[s];
            ps.round = r;
            ps.phase = "warm-up";
            ps.frame = 0;
            ps.frames = warmup;
            // Warm-up renders the orbit's last frames, leading into frame 0.
            for (std::uint32_t j = 0; j < warmup; ++j) {
                INK_TRY(one_frame((frames - warmup % frames + j) % frames, nullptr));
            }
            ps.phase = "frame";
            ps.frame = 0;
            ps.frames = frames;
            const std::size_t first = result.frames.size();
            const std::uint64_t pipelines_before = app.device().pipelines_created();
            for (std::uint32_t i = 0; i < frames; ++i) {
                FrameRecord record;
                record.style = s;
                record.round = r;
                record.frame = i;
                INK_TRY(one_frame(i, &record));
            }
            result.pipelines_during += app.device().pipelines_created() - pipelines_before;
            ps.phase = "drain";
            ps.frame = 0;
            ps.frames = result.drain_frames;
            for (std::uint32_t k = 0; k < result.drain_frames; ++k) {
                if (r == 0 && k == 0) {
                    app.offscreen()->request_readback();
                }
                INK_TRY(one_frame(SCREENSHOT_FRAME, nullptr));
            }
            app.device().wait_idle();
            if (r == 0) {
                auto shot = app.offscreen()->take_readback();
                if (!shot) {
                    return error(ErrorKind::Internal,
                                 "the screenshot of " + styles[s] + " was not read back");
                }
                result.screenshots[s] = std::move(*shot);
            }
            // What has not arrived by now never will (its queries were not all written).
            for (std::size_t i = first; i < result.frames.size(); ++i) {
                waiting.erase(result.frames[i].serial);
            }
            ProgressState done = ps;
            done.phase = "frame";
            done.frame = frames;
            done.frames = frames;
            progress.segment_done(done, timing::ns_to_ms(median_of(result.frames, first)));
        }
    }
    progress.finish();

    // Report only the passes that ran (a capture has no HUD); the rest would be columns of 0.
    std::vector<std::size_t> keep;
    for (std::size_t p = 0; p < pass_index.size(); ++p) {
        if (pass_ran[p]) {
            keep.push_back(p);
            result.passes.push_back(profiler.pass_names()[p]);
        }
    }
    for (FrameRecord& f : result.frames) {
        if (!f.gpu_valid) {
            f.gpu_ns.clear();
            continue;
        }
        std::vector<std::int64_t> kept;
        for (const std::size_t p : keep) {
            kept.push_back(p < f.gpu_ns.size() ? f.gpu_ns[p] : 0);
        }
        f.gpu_ns = std::move(kept);
    }
    if (opt.validate && app.device().validation_messages() > 0) {
        return error(ErrorKind::Internal, std::to_string(app.device().validation_messages()) +
                                              " validation messages (see above)");
    }
    return result;
}

} // namespace ink::capture
