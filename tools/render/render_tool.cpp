#include "render_tool.hpp"

#include <ink/app/level.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/procedural.hpp>
#include <ink/render/style_system.hpp>
#include <ink/styles/outline.hpp>
#include <ink/tools/cli.hpp>
#include <ink/tools/image_file.hpp>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ink::render_tool {
namespace {

// One object at the origin, lit by the default lights, framed by the default camera.
Result<void> spawn_mesh(app::App& app, const std::string& name) {
    auto mesh = render::make_named_mesh(name);
    if (!mesh) {
        return error(ErrorKind::InvalidInput, "--mesh " + name + ": unknown");
    }
    auto mesh_handle = app.renderer().add_mesh(*mesh);
    if (!mesh_handle) {
        return mesh_handle.error();
    }
    scene::MaterialData material;
    material.base_color = glm::vec4(0.85f, 0.32f, 0.22f, 1.0f);
    auto material_handle = app.renderer().add_material(material);
    if (!material_handle) {
        return material_handle.error();
    }
    ecs::World& world = app.world();
    ecs::Entity e = world.create();
    world.emplace<scene::Name>(e, scene::Name{name});
    world.emplace<scene::Transform>(e);
    world.emplace<scene::WorldTransform>(e);
    world.emplace<scene::Renderable>(e, scene::Renderable{*mesh_handle, *material_handle, true});
    world.emplace<scene::Style>(e);
    return {};
}

// The hatching options given, as the keys the styles' parser reads.
nlohmann::json hatch_options(const Options& opt) {
    nlohmann::json keys = nlohmann::json::object();
    if (!opt.tam.empty()) {
        keys["tam"] = opt.tam;
    }
    if (!opt.hatch_blend.empty()) {
        keys["blend"] = opt.hatch_blend;
    }
    if (!opt.hatch_coords.empty()) {
        keys["coords"] = opt.hatch_coords;
    }
    if (opt.hatch_scale_given) {
        keys["hatch_scale"] = opt.hatch_scale;
    }
    return keys;
}

// --style, --shades and the hatching options given on the command line apply to every object;
// other parameters stay. Options go through each object's style's own parser: styles that do
// not have them leave the keys unread.
Result<void> apply_style(app::App& app, const Options& opt, scene::StyleId style) {
    ecs::World& world = app.world();
    std::vector<ecs::Entity> renderables;
    world.view<scene::Renderable>().each(
        [&](ecs::Entity e, scene::Renderable&) { renderables.push_back(e); });
    const nlohmann::json shades = {{"shades", opt.shades}};
    const nlohmann::json hatching = hatch_options(opt);
    if (!hatching.empty()) {
        // Checked by every style once, so a bad --tam folder is refused even when no object is
        // drawn with a style that reads it.
        ecs::World scratch;
        const ecs::Entity e = scratch.create();
        for (std::size_t s = 0; s < app.styles().size(); ++s) {
            JsonReader in(hatching, "command line", "");
            INK_TRY(app.styles().parse_onto(in, static_cast<scene::StyleId>(s), scratch, e));
        }
    }
    for (const ecs::Entity e : renderables) {
        const scene::Style* current = world.try_get<scene::Style>(e);
        const scene::StyleId id = opt.style_given || current == nullptr ? style : current->id;
        world.emplace_or_replace<scene::Style>(e, scene::Style{id});
        if (opt.shades_given) {
            JsonReader in(shades, "--shades", "");
            INK_TRY(app.styles().parse_onto(in, id, world, e));
        }
        if (!hatching.empty()) {
            JsonReader in(hatching, "command line", "");
            INK_TRY(app.styles().parse_onto(in, id, world, e));
        }
    }
    return {};
}

// --outline gives every object that outline (none removes them); --outline-width and
// --outline-color alone change the outlines the objects already have. --edges sets the pass.
Result<void> apply_outlines(app::App& app, const Options& opt) {
    auto color = styles::parse_hex_color(opt.outline_color);
    if (!color) {
        return error(ErrorKind::InvalidInput,
                     "--outline-color " + opt.outline_color + ": " + color.error().message);
    }
    ecs::World& world = app.world();
    if (opt.outline_given) {
        std::optional<scene::OutlineMethod> method;
        if (!styles::parse_outline_method(opt.outline, method)) {
            return error(ErrorKind::InvalidInput, "--outline " + opt.outline + ": unknown");
        }
        std::optional<scene::Outline> outline;
        if (method) {
            outline = scene::Outline{};
            outline->method = *method;
            outline->width = opt.outline_width;
            outline->color = *color;
        }
        styles::set_outlines(world, outline);
    } else if (opt.outline_width_given || opt.outline_color_given) {
        world.view<scene::Outline>().each([&](scene::Outline& o) {
            o.width = opt.outline_width_given ? opt.outline_width : o.width;
            o.color = opt.outline_color_given ? *color : o.color;
        });
    }
    styles::EdgeSettings edges;
    if (!styles::parse_edge_method(opt.edges, edges.method)) {
        return error(ErrorKind::InvalidInput, "--edges " + opt.edges + ": unknown");
    }
    world.set_resource<styles::EdgeSettings>(edges);
    // An outline no pass draws would be a flag that does nothing.
    bool hull = false;
    bool lines = false;
    world.view<const scene::Outline>().each([&](const scene::Outline& o) {
        hull = hull || (o.enabled && o.method != scene::OutlineMethod::Edges);
        lines = lines || (o.enabled && o.method != scene::OutlineMethod::Hull);
    });
    const std::vector<std::string> passes = app.renderer().pass_names();
    const auto has = [&](const char* name) {
        return std::find(passes.begin(), passes.end(), name) != passes.end();
    };
    if ((hull && !has("hull")) || (lines && !has("edges"))) {
        return error(ErrorKind::Internal,
                     "outlines need the outline passes (add styles::OutlinePlugin to the App)");
    }
    return {};
}

} // namespace

ecs::Entity place_orbit_camera(app::App& app, const OrbitCamera& orbit) {
    ecs::World& world = app.world();
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    world.view<const scene::WorldTransform, const scene::Renderable>().each(
        [&](const scene::WorldTransform& wt, const scene::Renderable& r) {
            if (!r.mesh.valid()) {
                return;
            }
            const render::MeshInfo& mesh = app.renderer().mesh(r.mesh);
            for (int c = 0; c < 8; ++c) {
                const glm::vec3 corner((c & 1) != 0 ? mesh.bounds_max.x : mesh.bounds_min.x,
                                       (c & 2) != 0 ? mesh.bounds_max.y : mesh.bounds_min.y,
                                       (c & 4) != 0 ? mesh.bounds_max.z : mesh.bounds_min.z);
                const glm::vec3 p(wt.matrix * glm::vec4(corner, 1.0f));
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
        });
    if (lo.x > hi.x) {
        lo = glm::vec3(-1.0f);
        hi = glm::vec3(1.0f);
    }
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    const gpu::Extent extent = app.presenter().extent();
    const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
    scene::Camera camera;
    if (orbit.fov) {
        camera.yfov = glm::radians(*orbit.fov);
    }
    // The defaults are the view of a scene without a camera (render::frame_bounds).
    const float half =
        std::min(camera.yfov * 0.5f, std::atan(std::tan(camera.yfov * 0.5f) * aspect));
    const float distance = orbit.distance.value_or(radius / std::sin(half) * 1.05f);
    const glm::vec3 from = glm::normalize(glm::vec3(0.5f, 0.45f, 1.0f));
    const float azimuth = orbit.azimuth ? glm::radians(*orbit.azimuth) : std::atan2(from.x, from.z);
    const float elevation = orbit.elevation ? glm::radians(*orbit.elevation) : std::asin(from.y);
    const glm::vec3 eye =
        centre + distance * glm::vec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                      std::cos(elevation) * std::cos(azimuth));
    camera.znear = std::max(distance - radius * 1.5f, distance * 0.01f);
    camera.zfar = distance + radius * 1.5f;
    world.view<scene::Camera>().each([](scene::Camera& c) { c.active = false; });
    const glm::mat4 m = render::look_at_world(eye, centre);
    scene::Transform t;
    t.translation = eye;
    t.rotation = glm::quat_cast(glm::mat3(m));
    const ecs::Entity e = world.create();
    world.emplace<scene::Name>(e, scene::Name{"orbit camera"});
    world.emplace<scene::Transform>(e, t);
    world.emplace<scene::WorldTransform>(e, scene::WorldTransform{m});
    world.emplace<scene::Camera>(e, camera);
    return e;
}

void add_options(CLI::App& cli, Options& opt, const std::string& styles) {
    auto* source = cli.add_option_group("source");
    source->add_option(
        "--scene", opt.scene,
        "scene to render: glTF 2.0 (.gltf, .glb) or a level (.json, docs/levels.md)");
    source
        ->add_option("--mesh", opt.mesh,
                     "built-in mesh: sphere, torus, cube, plane, knot or cylinder (default torus)")
        ->check(CLI::IsMember({"sphere", "torus", "cube", "plane", "knot", "cylinder"}));
    source->require_option(0, 1);
    cli.add_option("--style", opt.style,
                   "shading style for every object: " + styles +
                       " (default: the scene's own, plain for --mesh)");
    cli.add_option("--shades", opt.shades, "n_s, shades per channel for the cel styles (default 4)")
        ->check(tools::number_in({1, 16, true}));
    cli.add_option("--tam", opt.tam,
                   "Tonal Art Map of the hatching styles: hatch, crosshatch, stipple, splotch or "
                   "a TAM folder (default: the scene's own, hatch)");
    cli.add_option("--hatch-blend", opt.hatch_blend,
                   "tone blend of the hatching styles (default two-tone; table1 and six-way need "
                   "a 6-tone TAM)")
        ->check(CLI::IsMember({"table1", "two-tone", "six-way"}));
    cli.add_option("--hatch-coords", opt.hatch_coords,
                   "where the TAM lies: uv (default; meshes without UVs use object), object "
                   "(triplanar) or screen")
        ->check(CLI::IsMember({"uv", "object", "screen"}));
    cli.add_option("--hatch-scale", opt.hatch_scale, "TAM tiles per UV unit (default 4)")
        ->check(tools::number_in({0, 1000, false, true}));
    cli.add_option("--outline", opt.outline,
                   "outline for every object: hull, edges, both, or none to remove the scene's "
                   "(default: the scene's own)")
        ->check(CLI::IsMember({"none", "hull", "edges", "both"}));
    cli.add_option("--outline-width", opt.outline_width,
                   "outline width in pixels, for every object's outline (default 2)")
        ->check(tools::number_in({0.01, 1000}));
    cli.add_option("--outline-color", opt.outline_color,
                   "outline colour RRGGBB as it shows on screen, for every object's outline "
                   "(default 000000)");
    cli.add_option("--edges", opt.edges,
                   "how edges are found: depth-normal (depth and normal targets) or colour "
                   "(Sobel on the colour image)")
        ->check(CLI::IsMember({"depth-normal", "colour"}))
        ->capture_default_str();
    cli.add_option("--distance", opt.distance,
                   "camera distance from the scene bounds' centre (default: the bounds fit)")
        ->check(tools::number_in({0, 1e9, false, true}));
    cli.add_option("--fov", opt.fov, "vertical field of view in degrees (default 45.8)")
        ->check(tools::number_in({1, 179}));
    cli.add_option("--azimuth", opt.azimuth,
                   "camera angle about the vertical axis in degrees; 0 looks from +Z, 90 from +X "
                   "(default 26.6)")
        ->check(tools::number_in({-1e6, 1e6}));
    cli.add_option("--elevation", opt.elevation,
                   "camera angle above the horizon in degrees (default 21.9)")
        ->check(tools::number_in({-89, 89}));
    tools::add_size_options(cli, opt.width, opt.height, "image");
    cli.add_flag("--hud", opt.hud, "draw the statistics overlay (FPS, frame and GPU pass times)");
    cli.add_option("--out", opt.out, "output image (.png)")->capture_default_str();
    tools::add_validate_flag(cli, opt.validate);
    tools::add_device_option(cli, opt.device);
    cli.add_option("--falloff-k", opt.falloff_k,
                   "k of the default lights' diffuse fall-off DFO = min(k/r^2, 1)")
        ->check(tools::number_in({0.0, 1e12, false, true}))
        ->capture_default_str();
}

void finish_options(const CLI::App& cli, Options& opt) {
    opt.style_given = cli.count("--style") > 0;
    opt.shades_given = cli.count("--shades") > 0;
    opt.hatch_scale_given = cli.count("--hatch-scale") > 0;
    opt.outline_given = cli.count("--outline") > 0;
    opt.outline_width_given = cli.count("--outline-width") > 0;
    opt.outline_color_given = cli.count("--outline-color") > 0;
    const auto given = [&](const char* flag, float value) {
        return cli.count(flag) > 0 ? std::optional<float>(value) : std::nullopt;
    };
    opt.camera.distance = given("--distance", opt.distance);
    opt.camera.fov = given("--fov", opt.fov);
    opt.camera.azimuth = given("--azimuth", opt.azimuth);
    opt.camera.elevation = given("--elevation", opt.elevation);
}

int run(const Options& opt, const std::function<void(app::App&)>& plugins) {
    if (auto color = styles::parse_hex_color(opt.outline_color); !color) {
        return tools::fail(TOOL,
                           "--outline-color " + opt.outline_color + ": " + color.error().message);
    }
    if (auto w = tools::check_writable(opt.out); !w) {
        return tools::fail(TOOL, w.error().message);
    }
    app::AppOptions options;
    options.size = {opt.width, opt.height};
    options.validate = opt.validate;
    options.device = opt.device;
    options.hud = opt.hud;
    auto created = app::App::create(options);
    if (!created) {
        return tools::fail(TOOL, created.error().message, created.error().exit_code());
    }
    app::App& app = **created;
    if (plugins) {
        plugins(app);
    }
    const auto style = app.styles().id_named(opt.style);
    if (!style) {
        return tools::fail(TOOL, "--style " + opt.style +
                                     ": unknown (registered: " + app.styles().name_list("|") + ")");
    }
    app.world().resource<render::FrameScene>().default_falloff_k = opt.falloff_k;
    if (!opt.scene.empty()) {
        auto loaded = app::load_scene_file(app, opt.scene);
        if (!loaded) {
            return tools::fail(TOOL, loaded.error().message, loaded.error().exit_code());
        }
    } else if (auto spawned = spawn_mesh(app, opt.mesh.empty() ? "torus" : opt.mesh); !spawned) {
        return tools::fail(TOOL, spawned.error().message, spawned.error().exit_code());
    }
    if (auto applied = apply_style(app, opt, *style); !applied) {
        return tools::fail(TOOL, applied.error().message, applied.error().exit_code());
    }
    if (auto outlined = apply_outlines(app, opt); !outlined) {
        return tools::fail(TOOL, outlined.error().message, outlined.error().exit_code());
    }
    if (app.hud() != nullptr) {
        std::vector<std::string> names;
        app.world().view<const scene::Style>().each([&](const scene::Style& s) {
            const std::string name(app.styles().name_of(s.id));
            if (std::find(names.begin(), names.end(), name) == names.end()) {
                names.push_back(name);
            }
        });
        app.hud()->set_styles(names);
    }
    if (auto prepared = app.prepare(); !prepared) {
        return tools::fail(TOOL, prepared.error().message, prepared.error().exit_code());
    }
    if (opt.camera.given()) {
        place_orbit_camera(app, opt.camera);
    }
    // With the HUD, a few frames first so its GPU rows have figures (they arrive 2 frames late).
    const int frames = opt.hud ? 4 : 1;
    for (int i = 0; i < frames; ++i) {
        if (i == frames - 1) {
            app.offscreen()->request_readback();
        }
        if (auto f = app.frame(); !f) {
            return tools::fail(TOOL, f.error().message, f.error().exit_code());
        }
    }
    app.device().wait_idle();
    auto image = app.offscreen()->take_readback();
    if (!image) {
        return tools::fail(TOOL, "frame readback did not complete", 1);
    }
    if (auto w = tools::write_image_file(opt.out, *image); !w) {
        return tools::fail(TOOL, w.error().message, w.error().exit_code());
    }
    if (opt.validate && app.device().validation_messages() > 0) {
        return tools::fail(TOOL,
                           std::to_string(app.device().validation_messages()) +
                               " validation messages (see above)",
                           1);
    }
    std::printf("%s\n", opt.out.c_str());
    return 0;
}

} // namespace ink::render_tool
