// The game with the App: a window (or an offscreen target), the level drawn with its looks, the
// player's camera, the keys, the HUD.
#include "game.hpp"
#include "param_panel.hpp"
#include "pick.hpp"
#include "simulation.hpp"
#include "style_override.hpp"

#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/core/log.hpp>
#include <ink/platform/window.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/tools/cli.hpp>
#include <ink/tools/image_file.hpp>

#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

namespace ink::game {
namespace {

constexpr const char* TOOL = "inkwell-game";
constexpr float MOUSE_DEGREES_PER_PIXEL = 0.1f;
constexpr float PICK_DISTANCE = 60.0f; // metres: the far side of the courtyard

using platform::Key;

// O: every Outline off, then each back to what the level said.
class OutlineToggle {
  public:
    void toggle(ecs::World& world) {
        m_on = !m_on;
        if (!m_on) {
            m_own.clear();
        }
        world.view<scene::Outline>().each([&](ecs::Entity e, scene::Outline& o) {
            if (!m_on) {
                m_own[e.index()] = o.enabled;
                o.enabled = false;
            } else if (const auto it = m_own.find(e.index()); it != m_own.end()) {
                o.enabled = it->second;
            }
        });
    }
    [[nodiscard]] bool on() const { return m_on; }

  private:
    bool m_on = true;
    std::unordered_map<std::uint32_t, bool> m_own;
};

// Everything the player system reads and writes; outlives the App that runs the system.
struct GameState {
    Simulation* sim = nullptr;
    app::App* app = nullptr;
    ecs::Entity camera = ecs::NULL_ENTITY;
    StyleOverride looks;
    OutlineToggle outlines;
    ParamPanel panel;
    glm::vec3 previous_eye{0.0f};
    bool paused = false; ///< draw without stepping (the screenshot frame)
    bool mouse_captured = false;
    bool outlines_warned = false; ///< "no outline pass" said once
};

void capture_mouse(GameState& g, bool capture) {
    if (platform::Window* w = g.app->window()) {
        w->capture_mouse(capture);
    }
    g.mouse_captured = capture;
}

// Whether any pass of the renderer draws outlines (an outline plugin adds one).
bool outlines_drawn(app::App& app) {
    // The outline plugin's passes (styles/outline): the inverted hull and the edge pass.
    const std::vector<std::string> names = app.renderer().pass_names();
    return std::find(names.begin(), names.end(), "hull") != names.end() ||
           std::find(names.begin(), names.end(), "edges") != names.end();
}

// The name the style library gives an object's style now.
std::string style_of(GameState& g, const ecs::World& world, ecs::Entity e) {
    const scene::Style* s = world.try_get<scene::Style>(e);
    return std::string(g.app->styles().name_of(s != nullptr ? s->id : scene::DEFAULT_STYLE));
}

// The object under the crosshair: the player's view ray against every visible object's bounds.
std::optional<ecs::Entity> object_under_crosshair(GameState& g, ecs::World& world) {
    CharacterController& player = g.sim->player();
    PickRay ray;
    ray.origin = player.eye();
    ray.direction = player.view_rotation() * glm::vec3(0.0f, 0.0f, -1.0f);
    ray.max_distance = PICK_DISTANCE;
    const RayHit hit = g.sim->world().ray(ray.origin, ray.origin + ray.direction * PICK_DISTANCE);
    if (hit.hit) {
        ray.surface = hit.fraction * PICK_DISTANCE;
    }
    std::vector<PickBox> boxes;
    world.view<const scene::Renderable, const scene::WorldTransform>().each(
        [&](ecs::Entity e, const scene::Renderable& r, const scene::WorldTransform& wt) {
            if (r.visible && r.mesh.valid()) {
                const render::MeshInfo& mesh = g.app->renderer().mesh(r.mesh);
                boxes.push_back({e, wt.matrix, mesh.bounds_min, mesh.bounds_max});
            }
        });
    return pick(boxes, ray);
}

void open_panel(GameState& g, ecs::World& world) {
    const std::optional<ecs::Entity> target = object_under_crosshair(g, world);
    std::string name;
    if (target) {
        const scene::Name* n = world.try_get<scene::Name>(*target);
        name = n != nullptr && !n->value.empty() ? n->value
                                                 : "object " + std::to_string(target->index());
        log::info("game", "F1 panel: {} ({})", name, style_of(g, world, *target));
    } else {
        log::info("game", "F1 panel: nothing under the crosshair");
    }
    g.panel.open(target, std::move(name));
}

// The panel's keys while it is open: rows, values, picking again.
void panel_key(GameState& g, ecs::World& world, ScriptKey key) {
    if (key == ScriptKey::Tab) {
        open_panel(g, world);
        return;
    }
    const std::optional<ecs::Entity> target = g.panel.target();
    if (!target || !world.valid(*target)) {
        return;
    }
    const std::string style = style_of(g, world, *target);
    if (key == ScriptKey::Up || key == ScriptKey::Down) {
        g.panel.select(world, style, key == ScriptKey::Up ? -1 : 1);
        return;
    }
    const std::optional<PanelRow> changed =
        g.panel.adjust(world, style, key == ScriptKey::Right ? 1 : -1);
    if (!changed) {
        return;
    }
    log::info("game", "{}: {} = {}", g.panel.target_name(), changed->label, changed->value);
    // Shades, bands, blends and coordinates are specialisation constants: make the pipeline
    // now, between this frame's systems, rather than draw a stand-in.
    if (auto made = g.app->prewarm(); !made) {
        log::error("game", "the edited look has no pipeline: {}", made.error().message);
    }
}

// The panel on the HUD. Its rows change only through keys (the panel's, 0-6, O), so it is
// rebuilt after each view key, not every frame.
void show_panel(GameState& g, ecs::World& world) {
    render::Hud* hud = g.app->hud();
    if (hud == nullptr) {
        return;
    }
    hud->crosshair = g.panel.is_open();
    if (!g.panel.is_open()) {
        hud->set_panel({});
        return;
    }
    const std::optional<ecs::Entity> target = g.panel.target();
    const std::string style =
        target && world.valid(*target) ? style_of(g, world, *target) : std::string();
    hud->set_panel(g.panel.lines(world, style));
}

// A view key pressed (by the player or a script): styles, outlines, HUD, panel.
void view_key(GameState& g, ecs::World& world, ScriptKey key) {
    if (key >= ScriptKey::Num0 && key <= ScriptKey::Num6) {
        const int digit = static_cast<int>(key) - static_cast<int>(ScriptKey::Num0);
        if (const std::optional<int> choice = style_choice_of_key(digit)) {
            g.looks.apply(world, g.app->styles(), *choice);
            if (g.app->hud() != nullptr) {
                g.app->hud()->set_styles(g.looks.styles_in_use(world, g.app->styles()));
            }
        }
    } else if (key == ScriptKey::O) {
        g.outlines.toggle(world);
        if (!g.outlines_warned && !outlines_drawn(*g.app)) {
            log::warn("game", "O toggles the outlines, but no outline pass is registered yet: "
                              "none are drawn");
            g.outlines_warned = true;
        }
    } else if (key == ScriptKey::H) {
        if (g.app->hud() != nullptr) {
            g.app->hud()->toggle();
        }
    } else if (key == ScriptKey::F1) {
        if (g.panel.is_open()) {
            g.panel.close();
        } else {
            open_panel(g, world);
        }
    } else if (g.panel.is_open()) {
        panel_key(g, world, key);
    }
    show_panel(g, world);
}

// The player's keys that change what is shown, and Esc; a window only.
void handle_view_keys(GameState& g, ecs::World& world, platform::InputState& in) {
    const std::pair<Key, ScriptKey> keys[] = {
        {Key::Num0, ScriptKey::Num0}, {Key::Num1, ScriptKey::Num1},   {Key::Num2, ScriptKey::Num2},
        {Key::Num3, ScriptKey::Num3}, {Key::Num4, ScriptKey::Num4},   {Key::Num5, ScriptKey::Num5},
        {Key::Num6, ScriptKey::Num6}, {Key::O, ScriptKey::O},         {Key::H, ScriptKey::H},
        {Key::F1, ScriptKey::F1},     {Key::Up, ScriptKey::Up},       {Key::Down, ScriptKey::Down},
        {Key::Left, ScriptKey::Left}, {Key::Right, ScriptKey::Right}, {Key::Tab, ScriptKey::Tab}};
    for (const auto& [platform_key, key] : keys) {
        if (in.was_pressed(platform_key)) {
            view_key(g, world, key);
        }
    }
    if (in.was_pressed(Key::Escape)) {
        if (g.mouse_captured) {
            capture_mouse(g, false); // the first Esc frees the cursor
        } else {
            in.quit_requested = true; // the second quits
        }
    } else if (in.was_pressed(Key::MouseLeft) && !g.mouse_captured) {
        capture_mouse(g, true);
    }
}

// A script's events the simulation leaves to the game: view keys and window events.
void handle_script_events(GameState& g, ecs::World& world, const std::vector<ScriptEvent>& events) {
    platform::Window* w = g.app->window();
    for (const ScriptEvent& e : events) {
        if (e.action == ScriptAction::Press) {
            view_key(g, world, e.key);
        } else if (w == nullptr) {
            continue; // headless: there is no window to resize or minimise
        } else if (e.action == ScriptAction::Resize) {
            w->set_size(static_cast<std::uint32_t>(e.a), static_cast<std::uint32_t>(e.b));
        } else if (e.action == ScriptAction::Minimize) {
            w->minimize();
        } else if (e.action == ScriptAction::Restore) {
            w->restore();
        }
    }
}

// The Update system: input, fixed steps, the camera.
void player_system(GameState& g, ecs::World& world) {
    Simulation& sim = *g.sim;
    platform::InputState& in = world.resource<platform::InputState>();
    const app::Time& time = world.resource<app::Time>();
    float alpha = 1.0f;
    if (!g.paused && sim.scripted()) {
        // Scripted: exactly one fixed step per frame, whatever the frame took.
        handle_script_events(g, world, sim.apply_due_events());
        g.previous_eye = sim.player().eye();
        sim.step();
    } else if (!g.paused) {
        handle_view_keys(g, world, in);
        HeldKeys& keys = sim.keys();
        keys.down = {in.is_down(Key::W), in.is_down(Key::A),     in.is_down(Key::S),
                     in.is_down(Key::D), in.is_down(Key::Space), in.is_down(Key::LeftShift)};
        if (g.mouse_captured) {
            sim.player().look(-in.mouse_delta.x * MOUSE_DEGREES_PER_PIXEL,
                              -in.mouse_delta.y * MOUSE_DEGREES_PER_PIXEL);
        }
        for (int i = 0; i < time.fixed_steps; ++i) {
            g.previous_eye = sim.player().eye();
            sim.step();
        }
        alpha = static_cast<float>(time.alpha);
    }
    // Between the last two steps by the fixed step's leftover (smooth at any frame rate); the
    // view turns at once.
    scene::Transform& t = world.patch<scene::Transform>(g.camera);
    t.translation =
        sim.scripted() ? sim.player().eye() : glm::mix(g.previous_eye, sim.player().eye(), alpha);
    t.rotation = sim.player().view_rotation();
}

ecs::Entity make_camera(ecs::World& world) {
    // The level's own cameras stay, switched off: the player's eye is the view.
    world.view<scene::Camera>().each([](scene::Camera& c) { c.active = false; });
    const ecs::Entity e = world.create();
    world.emplace<scene::Name>(e, scene::Name{"player camera"});
    world.emplace<scene::Transform>(e);
    world.emplace<scene::WorldTransform>(e);
    scene::Camera camera;
    camera.yfov = glm::radians(PLAYER_FOV_DEG);
    camera.znear = 0.05f;
    camera.zfar = 400.0f;
    world.emplace<scene::Camera>(e, camera);
    return e;
}

} // namespace

int run_with_app(const GameOptions& options, GameInputs& inputs) {
    GameState g; // before the App: the App's schedule refers to it
    app::AppOptions app_options;
    app_options.title =
        "inkwell-game - " + std::filesystem::path(inputs.level_path).stem().string();
    app_options.windowed = !options.headless;
    app_options.size = {options.width, options.height};
    app_options.validate = options.validate;
    app_options.device = options.device;
    app_options.hud = true;
    app_options.hud_key = std::nullopt; // H toggles it; F1 is the parameter panel's key
    auto created = app::App::create(app_options);
    if (!created) {
        return tools::fail(TOOL, created.error().message, created.error().exit_code());
    }
    app::App& app = **created;
    g.app = &app;
    // The styles of keys 1-4 (and every style a level may name that is built in); hatch and
    // combined draw plain until their plugins are added here.
    app.add_plugin(styles::BuiltinStyles{});
    if (app.hud() != nullptr) {
        app.hud()->enabled = options.hud;
    }
    auto level = app::add_model(app, inputs.model, inputs.level_path, app::UnknownStyle::Plain);
    if (!level) {
        return tools::fail(TOOL, level.error().message, level.error().exit_code());
    }
    ecs::World& world = app.world();
    g.camera = make_camera(world);
    g.looks.capture(world);
    if (app.hud() != nullptr) {
        app.hud()->set_styles(g.looks.styles_in_use(world, app.styles()));
    }

    Simulation sim(inputs.geometry, player_settings(), 1.0 / app.options().fixed_hz);
    g.sim = &sim;
    if (inputs.script) {
        sim.set_script(*inputs.script);
    }
    if (!options.trace.empty()) {
        auto trace = TraceWriter::open(options.trace);
        if (!trace) {
            return tools::fail(TOOL, trace.error().message, trace.error().exit_code());
        }
        sim.set_trace(std::move(*trace));
    }
    g.previous_eye = sim.player().eye();
    app.schedule().add_system(ecs::Stage::Update, "player",
                              [&g](ecs::World& w) { player_system(g, w); });
    if (auto prepared = app.prepare(); !prepared) {
        return tools::fail(TOOL, prepared.error().message, prepared.error().exit_code());
    }
    if (app.window() != nullptr && !sim.scripted()) {
        capture_mouse(g, true);
    }

    for (std::uint64_t frame = 0; options.frames == 0 || frame < options.frames; ++frame) {
        if (sim.script_finished()) {
            break;
        }
        auto more = app.frame();
        if (!more) {
            return tools::fail(TOOL, more.error().message, more.error().exit_code());
        }
        if (!*more) {
            break; // the window closed, or Esc twice
        }
    }
    if (!options.screenshot.empty() && app.offscreen() != nullptr) {
        // One more frame of the final state, read back.
        g.paused = true;
        app.offscreen()->request_readback();
        if (auto f = app.frame(); !f) {
            return tools::fail(TOOL, f.error().message, f.error().exit_code());
        }
        app.device().wait_idle();
        auto image = app.offscreen()->take_readback();
        if (!image) {
            return tools::fail(TOOL, "the screenshot was not read back", 1);
        }
        if (auto w = tools::write_image_file(options.screenshot, *image); !w) {
            return tools::fail(TOOL, w.error().message, w.error().exit_code());
        }
    }
    app.device().wait_idle();
    if (auto done = sim.finish(); !done) {
        return tools::fail(TOOL, done.error().message, done.error().exit_code());
    }
    if (options.validate && app.device().validation_messages() > 0) {
        return tools::fail(TOOL,
                           std::to_string(app.device().validation_messages()) +
                               " validation messages (see above)",
                           1);
    }
    return 0;
}

} // namespace ink::game
