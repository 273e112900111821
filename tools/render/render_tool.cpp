#include "render_tool.hpp"

#include <ink/app/level.hpp>
#include <ink/render/procedural.hpp>
#include <ink/render/style_system.hpp>
#include <ink/tools/cli.hpp>
#include <ink/tools/image_file.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>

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

// --style / --shades given on the command line apply to every object; other parameters stay.
Result<void> apply_style(app::App& app, const Options& opt, scene::StyleId style) {
    ecs::World& world = app.world();
    std::vector<ecs::Entity> renderables;
    world.view<scene::Renderable>().each(
        [&](ecs::Entity e, scene::Renderable&) { renderables.push_back(e); });
    const nlohmann::json shades = {{"shades", opt.shades}};
    for (const ecs::Entity e : renderables) {
        const scene::Style* current = world.try_get<scene::Style>(e);
        const scene::StyleId id = opt.style_given || current == nullptr ? style : current->id;
        world.emplace_or_replace<scene::Style>(e, scene::Style{id});
        if (opt.shades_given) {
            // Through the style's own parser: styles without n_s leave the key unread.
            JsonReader in(shades, "--shades", "");
            INK_TRY(app.styles().parse_onto(in, id, world, e));
        }
    }
    return {};
}

} // namespace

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
    cli.add_option("--outline", opt.outline, "outline method: none (hull, edges, both: not built)")
        ->check(CLI::IsMember({"none", "hull", "edges", "both"}))
        ->capture_default_str();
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
}

int run(const Options& opt, const std::function<void(app::App&)>& plugins) {
    if (opt.outline != "none") {
        return tools::fail(TOOL, "--outline " + opt.outline +
                                     ": outlines are not built yet (only 'none')");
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
