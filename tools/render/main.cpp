// inkwell-render: renders one frame of a built-in mesh, a level or a glTF scene to an image.
#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/render/procedural.hpp>
#include <ink/render/style_system.hpp>
#include <ink/scene/style_names.hpp>
#include <ink/tools/cli.hpp>
#include <ink/tools/image_file.hpp>

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

constexpr const char* TOOL = "inkwell-render";

struct Options {
    std::string scene;
    std::string mesh;
    std::string style = "plain";
    bool style_given = false;
    int shades = 4;
    bool shades_given = false;
    std::string outline = "none";
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    bool hud = false;
    std::string out = "inkwell.png";
    bool validate = false;
    std::string device;
    float falloff_k = 10000.0f;
};

// One object at the origin, lit by the default lights, framed by the default camera.
ink::Result<void> spawn_mesh(ink::app::App& app, const std::string& name) {
    auto mesh = ink::render::make_named_mesh(name);
    if (!mesh) {
        return ink::error(ink::ErrorKind::InvalidInput, "--mesh " + name + ": unknown");
    }
    auto mesh_handle = app.renderer().add_mesh(*mesh);
    if (!mesh_handle) {
        return mesh_handle.error();
    }
    ink::scene::MaterialData material;
    material.base_color = glm::vec4(0.85f, 0.32f, 0.22f, 1.0f);
    auto material_handle = app.renderer().add_material(material);
    if (!material_handle) {
        return material_handle.error();
    }
    ink::ecs::World& world = app.world();
    ink::ecs::Entity e = world.create();
    world.emplace<ink::scene::Name>(e, ink::scene::Name{name});
    world.emplace<ink::scene::Transform>(e);
    world.emplace<ink::scene::WorldTransform>(e);
    world.emplace<ink::scene::Renderable>(
        e, ink::scene::Renderable{*mesh_handle, *material_handle, true});
    world.emplace<ink::scene::Style>(e);
    return {};
}

// --style / --shades given on the command line apply to every object.
void apply_style(ink::app::App& app, const Options& opt, ink::scene::ShadingModel model) {
    ink::ecs::World& world = app.world();
    world.view<ink::scene::Renderable>().each([&](ink::ecs::Entity e, ink::scene::Renderable&) {
        ink::scene::Style* style = world.try_get<ink::scene::Style>(e);
        ink::scene::Style s = style != nullptr ? *style : ink::scene::Style{};
        if (opt.style_given || style == nullptr) {
            s.model = model;
        }
        if (opt.shades_given) {
            s.shades = static_cast<std::uint8_t>(opt.shades);
        }
        world.emplace_or_replace<ink::scene::Style>(e, s);
    });
}

int run(const Options& opt) {
    if (opt.outline != "none") {
        return ink::tools::fail(TOOL, "--outline " + opt.outline +
                                          ": outlines are not built yet (only 'none')");
    }
    if (auto w = ink::tools::check_writable(opt.out); !w) {
        return ink::tools::fail(TOOL, w.error().message);
    }
    auto model = ink::scene::shading_model_named(opt.style);

    ink::app::AppOptions options;
    options.size = {opt.width, opt.height};
    options.validate = opt.validate;
    options.device = opt.device;
    options.hud = opt.hud;
    auto created = ink::app::App::create(options);
    if (!created) {
        return ink::tools::fail(TOOL, created.error().message, created.error().exit_code());
    }
    ink::app::App& app = **created;
    if (!model || app.styles().find(*model) == nullptr) {
        std::string known;
        for (const auto& n : app.styles().names()) {
            known += (known.empty() ? "" : "|") + n;
        }
        const char* why =
            model ? ": not built yet (hatching is a later issue; built: " : ": unknown (";
        return ink::tools::fail(TOOL, "--style " + opt.style + why + known + ")");
    }
    app.world().resource<ink::render::FrameScene>().default_falloff_k = opt.falloff_k;
    if (!opt.scene.empty()) {
        auto loaded = ink::app::load_scene_file(app, opt.scene);
        if (!loaded) {
            return ink::tools::fail(TOOL, loaded.error().message, loaded.error().exit_code());
        }
    } else if (auto spawned = spawn_mesh(app, opt.mesh.empty() ? "torus" : opt.mesh); !spawned) {
        return ink::tools::fail(TOOL, spawned.error().message, spawned.error().exit_code());
    }
    apply_style(app, opt, *model);
    if (app.hud() != nullptr) {
        std::vector<std::string> names;
        app.world().view<const ink::scene::Style>().each([&](const ink::scene::Style& s) {
            const std::string name(ink::scene::shading_model_name(s.model));
            if (std::find(names.begin(), names.end(), name) == names.end()) {
                names.push_back(name);
            }
        });
        app.hud()->set_styles(names);
    }
    if (auto prepared = app.prepare(); !prepared) {
        return ink::tools::fail(TOOL, prepared.error().message, prepared.error().exit_code());
    }
    // With the HUD, a few frames first so its GPU rows have figures (they arrive 2 frames late).
    const int frames = opt.hud ? 4 : 1;
    for (int i = 0; i < frames; ++i) {
        if (i == frames - 1) {
            app.offscreen()->request_readback();
        }
        if (auto f = app.frame(); !f) {
            return ink::tools::fail(TOOL, f.error().message, f.error().exit_code());
        }
    }
    app.device().wait_idle();
    auto image = app.offscreen()->take_readback();
    if (!image) {
        return ink::tools::fail(TOOL, "frame readback did not complete", 1);
    }
    if (auto w = ink::tools::write_image_file(opt.out, *image); !w) {
        return ink::tools::fail(TOOL, w.error().message, w.error().exit_code());
    }
    if (opt.validate && app.device().validation_messages() > 0) {
        return ink::tools::fail(TOOL,
                                std::to_string(app.device().validation_messages()) +
                                    " validation messages (see above)",
                                1);
    }
    std::printf("%s\n", opt.out.c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App cli{"Renders one frame of a built-in mesh, a level (.json) or a glTF scene to an "
                 "image file.",
                 TOOL};
    auto* source = cli.add_option_group("source");
    source->add_option(
        "--scene", opt.scene,
        "scene to render: glTF 2.0 (.gltf, .glb) or a level (.json, docs/levels.md)");
    source
        ->add_option("--mesh", opt.mesh,
                     "built-in mesh: sphere, torus, cube, plane, knot or cylinder (default torus)")
        ->check(CLI::IsMember({"sphere", "torus", "cube", "plane", "knot", "cylinder"}));
    source->require_option(0, 1);
    auto* style = cli.add_option("--style", opt.style,
                                 "shading style for every object: plain, cel-rgb, cel-hsl, "
                                 "cel-bands (default: the scene's own, plain for --mesh)");
    auto* shades = cli.add_option("--shades", opt.shades,
                                  "n_s, shades per channel for the cel styles (default 4)")
                       ->check(ink::tools::number_in({1, 16, true}));
    cli.add_option("--outline", opt.outline, "outline method: none (hull, edges, both: not built)")
        ->check(CLI::IsMember({"none", "hull", "edges", "both"}))
        ->capture_default_str();
    ink::tools::add_size_options(cli, opt.width, opt.height, "image");
    cli.add_flag("--hud", opt.hud, "draw the statistics overlay (FPS, frame and GPU pass times)");
    cli.add_option("--out", opt.out, "output image (.png)")->capture_default_str();
    ink::tools::add_validate_flag(cli, opt.validate);
    ink::tools::add_device_option(cli, opt.device);
    cli.add_option("--falloff-k", opt.falloff_k,
                   "k of the default lights' diffuse fall-off DFO = min(k/r^2, 1)")
        ->check(ink::tools::number_in({0.0, 1e12, false, true}))
        ->capture_default_str();
    if (auto code = ink::tools::parse_cli(cli, argc, argv)) {
        return *code;
    }
    opt.style_given = style->count() > 0;
    opt.shades_given = shades->count() > 0;
    return run(opt);
}
