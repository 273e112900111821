#include "capture_run.hpp"

#include "camera_path.hpp"
#include "statistics.hpp"
#include "walk.hpp"

#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/assets/gltf_loader.hpp>
#include <ink/core/malloc_tuning.hpp>
#include <ink/core/paths.hpp>
#include <ink/render/camera.hpp>
#include <ink/scene/components.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/styles/outline.hpp>
#include <ink/timing/frame_summary.hpp>

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cctype>
#include <controller.hpp>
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

// One measured segment per round: a style under an outline, or the scene as authored.
struct Segment {
    scene::StyleId style = 0;
    std::optional<scene::Outline> outline;
    bool authored = false; ///< LEVEL_SEGMENT: each object's own style and outline
};

// Each renderable's style and outline as the scene made them (LEVEL_SEGMENT restores them).
struct Authored {
    std::vector<std::optional<scene::Style>> styles;
    std::vector<std::optional<scene::Outline>> outlines;
};

Authored record_authored(const ecs::World& world, const std::vector<ecs::Entity>& renderables) {
    Authored a;
    for (const ecs::Entity e : renderables) {
        const auto* style = world.try_get<scene::Style>(e);
        const auto* outline = world.try_get<scene::Outline>(e);
        a.styles.push_back(style != nullptr ? std::optional(*style) : std::nullopt);
        a.outlines.push_back(outline != nullptr ? std::optional(*outline) : std::nullopt);
    }
    return a;
}

void restore_authored(ecs::World& world, const std::vector<ecs::Entity>& renderables,
                      const Authored& a) {
    for (std::size_t i = 0; i < renderables.size(); ++i) {
        const ecs::Entity e = renderables[i];
        if (a.styles[i]) {
            world.emplace_or_replace<scene::Style>(e, *a.styles[i]);
        } else {
            world.remove<scene::Style>(e);
        }
        if (a.outlines[i]) {
            world.emplace_or_replace<scene::Outline>(e, *a.outlines[i]);
        } else {
            world.remove<scene::Outline>(e);
        }
    }
}

void apply_segment(ecs::World& world, const std::vector<ecs::Entity>& renderables,
                   const Segment& segment, const Authored& authored) {
    if (segment.authored) {
        restore_authored(world, renderables, authored);
        return;
    }
    apply_style(world, renderables, segment.style);
    styles::set_outlines(world, segment.outline);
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

Result<std::vector<std::string>> parse_outline_list(const std::string& list) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = list.substr(start, comma - start);
        std::optional<scene::OutlineMethod> method;
        if (!styles::parse_outline_method(name, method)) {
            return error(ErrorKind::InvalidInput,
                         "--outline: unknown outline '" + name + "' (none|hull|edges|both)");
        }
        if (std::find(out.begin(), out.end(), name) != out.end()) {
            return error(ErrorKind::InvalidInput, "--outline: '" + name + "' is listed twice");
        }
        out.push_back(name);
        start = comma + 1;
    }
    return out;
}

std::filesystem::path default_scene() {
    return asset_dir() / "levels" / "courtyard.gltf";
}

Result<CaptureResult> run_capture(const Options& opt, const std::vector<std::string>& styles,
                                  Progress& progress, const std::atomic<bool>& stop,
                                  const Plugins& plugins) {
    CaptureResult result;
    result.options = opt;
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
    auto outlines = parse_outline_list(opt.outline);
    if (!outlines) {
        return outlines.error();
    }
    auto color = styles::parse_hex_color(opt.outline_color);
    if (!color) {
        return error(ErrorKind::InvalidInput,
                     "--outline-color " + opt.outline_color + ": " + color.error().message);
    }
    styles::EdgeSettings edges;
    if (!styles::parse_edge_method(opt.edges, edges.method)) {
        return error(ErrorKind::InvalidInput, "--edges " + opt.edges + ": unknown");
    }
    const std::vector<std::string> passes = app.renderer().pass_names();
    const auto has = [&](const char* pass) {
        return std::find(passes.begin(), passes.end(), pass) != passes.end();
    };
    if (*outlines != std::vector<std::string>{"none"} && (!has("hull") || !has("edges"))) {
        return error(ErrorKind::Internal,
                     "--outline needs the outline passes (add styles::OutlinePlugin to the App)");
    }
    // Each style under each outline, in that order within a round.
    std::vector<Segment> segments;
    for (const std::string& name : styles) {
        if (name == LEVEL_SEGMENT) {
            Segment segment;
            segment.authored = true;
            segments.push_back(segment);
            result.styles.push_back(name);
            continue;
        }
        const auto id = app.styles().id_named(name);
        if (!id) {
            return error(ErrorKind::InvalidInput,
                         "--styles: unknown style '" + name +
                             "' (registered: " + app.styles().name_list("|") + ")");
        }
        for (const std::string& o : *outlines) {
            Segment segment{*id, std::nullopt};
            std::optional<scene::OutlineMethod> method;
            (void)styles::parse_outline_method(o, method);
            if (method) {
                segment.outline = scene::Outline{};
                segment.outline->method = *method;
                segment.outline->width = opt.outline_width;
                segment.outline->color = *color;
            }
            segments.push_back(segment);
            result.styles.push_back(method ? name + "+" + o : name);
        }
    }

    const std::filesystem::path scene_path =
        opt.scene.empty() ? default_scene() : std::filesystem::path(opt.scene);
    std::string ext = scene_path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const bool gltf = ext == ".gltf" || ext == ".glb";
    const bool scene_camera = opt.camera == "scene";
    if (scene_camera && !opt.walk.empty() && opt.walk != "orbit") {
        return error(ErrorKind::InvalidInput,
                     "--camera scene keeps the scene's camera still: it takes no --walk");
    }
    if (!gltf && !opt.walk.empty() && opt.walk != "orbit") {
        return error(ErrorKind::InvalidInput,
                     "--walk " + opt.walk + ": walks need a glTF level with a spawn point");
    }
    std::vector<scene::Transform> walk;
    std::filesystem::path walk_file;
    Result<app::LevelInfo> level = error(ErrorKind::Internal, "no level loaded");
    if (gltf) {
        // Loaded once, for drawing and, with a walk, for the walk's collision.
        auto model = assets::load_gltf(scene_path);
        if (!model) {
            return model.error();
        }
        if (opt.walk != "orbit" && !scene_camera) {
            walk_file =
                opt.walk.empty() ? walk_beside(scene_path) : std::filesystem::path(opt.walk);
        }
        if (!walk_file.empty()) {
            auto eyes = simulate_walk(*model, scene_path.filename().string(), walk_file);
            if (!eyes) {
                return eyes.error();
            }
            walk = std::move(*eyes);
        }
        // The capture draws every object in the style it measures: a style the level names
        // but no plugin registers is no reason to refuse it.
        level = app::add_model(app, *model, scene_path, app::UnknownStyle::Plain);
    } else {
        level = app::load_scene_file(app, scene_path);
    }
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
    // off and the capture places its own. A walk always has its own (the player's eye).
    // --camera scene keeps the first active camera wherever it is in the tree, and never moves it.
    std::optional<ecs::Entity> camera;
    world.view<scene::Camera>().each([&](ecs::Entity e, scene::Camera& c) {
        if (!camera && walk.empty() && c.active && (scene_camera || !world.has<scene::Parent>(e))) {
            camera = e;
        } else {
            c.active = false;
        }
    });
    if (scene_camera && !camera) {
        return error(ErrorKind::InvalidInput,
                     "--camera scene: " + scene_path.string() + " has no active camera");
    }
    if (!walk.empty()) {
        scene::Camera eye;
        eye.yfov = glm::radians(game::PLAYER_FOV_DEG);
        eye.zfar = 400.0f;
        camera = world.create();
        world.emplace<scene::Name>(*camera, scene::Name{"capture walk camera"});
        world.emplace<scene::Transform>(*camera, walk.front());
        world.emplace<scene::WorldTransform>(*camera);
        world.emplace<scene::Camera>(*camera, eye);
    }
    result.scene = {scene_path.string(), level->name, level->triangles, renderables.size()};

    // The camera moves and the scene time is pinned from the path frame alone, so frame i looks
    // the same for every style, round and run (styles may animate with time).
    app.schedule().add_system(ecs::Stage::Update, "capture_path", [&state](ecs::World& w) {
        if (!state.path.still) {
            w.patch<scene::Transform>(state.camera) = camera_transform(state.path, state.frame);
        }
        w.resource<app::Time>().elapsed_seconds = static_cast<double>(state.frame) / 60.0;
    });
    world.set_resource<styles::EdgeSettings>(edges);
    const Authored authored = record_authored(world, renderables);
    apply_segment(world, renderables, segments.front(), authored);
    INK_TRY(app.prepare()); // prewarms every registered style for every object

    if (!walk.empty()) {
        state.camera = *camera;
        const double seconds = static_cast<double>(walk.size()) / timing::FixedStep::DEFAULT_HZ;
        state.path = make_walk(std::move(walk), static_cast<std::uint32_t>(opt.frames), opt.seed);
        state.path.walk_seconds = seconds;
        state.path.walk_file = walk_file.string();
    } else if (scene_camera) {
        state.camera = *camera;
        state.path.period = static_cast<std::uint32_t>(opt.frames);
        state.path.still = true;
    } else {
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
    }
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
    ps.total = std::uint64_t{rounds} * segments.size() * (warmup + frames + result.drain_frames);
    result.screenshots.resize(segments.size());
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
        for (std::uint32_t s = 0; s < segments.size(); ++s) {
            apply_segment(world, renderables, segments[s], authored);
            ps.style = result.styles[s];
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
                                 "the screenshot of " + result.styles[s] + " was not read back");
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
