// The game: a window by default; `--headless --frames N [--validate] [--out FILE.png]` for CI.
#include "game.hpp"

#include <ink/app/app.hpp>
#include <ink/app/level.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/tools/cli.hpp>
#include <ink/tools/image_file.hpp>

#include <cstdint>
#include <cstdio>
#include <string>

namespace {

struct Options {
    std::string scene = GAME_ASSET_DIR "/scene.gltf";
    bool headless = false;
    std::uint64_t frames = 0; // 0: until the window closes (headless: 1)
    std::string out;
    bool validate = false;
    std::string device;
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
};

int run(const Options& opt) {
    ink::app::AppOptions options;
    options.title = GAME_NAME;
    options.windowed = !opt.headless;
    options.size = {opt.width, opt.height};
    options.validate = opt.validate;
    options.device = opt.device;
    auto created = ink::app::App::create(options);
    if (!created) {
        return ink::tools::fail(GAME_NAME, created.error().message, created.error().exit_code());
    }
    ink::app::App& app = **created;
    app.add_plugin(ink::styles::BuiltinStyles{}); // plain, cel-rgb, cel-hsl, cel-bands

    auto loaded = ink::app::load_scene_file(app, opt.scene);
    if (!loaded) {
        return ink::tools::fail(GAME_NAME, loaded.error().message, loaded.error().exit_code());
    }
    for (const std::string& warning : loaded->warnings) {
        std::fprintf(stderr, "%s: %s\n", GAME_NAME, warning.c_str());
    }
    if (auto ready = game::setup(app); !ready) {
        return ink::tools::fail(GAME_NAME, ready.error().message, ready.error().exit_code());
    }
    if (auto prepared = app.prepare(); !prepared) {
        return ink::tools::fail(GAME_NAME, prepared.error().message, prepared.error().exit_code());
    }

    const std::uint64_t frames = opt.headless && opt.frames == 0 ? 1 : opt.frames;
    for (std::uint64_t i = 0; frames == 0 || i < frames; ++i) {
        if (!opt.out.empty() && i + 1 == frames) {
            app.offscreen()->request_readback(); // headless: keep the last frame
        }
        auto more = app.frame();
        if (!more) {
            return ink::tools::fail(GAME_NAME, more.error().message, more.error().exit_code());
        }
        if (!*more) {
            break;
        }
    }
    app.device().wait_idle();
    if (!opt.out.empty()) {
        auto image = app.offscreen()->take_readback();
        if (!image) {
            return ink::tools::fail(GAME_NAME, "frame readback did not complete", 1);
        }
        if (auto written = ink::tools::write_image_file(opt.out, *image); !written) {
            return ink::tools::fail(GAME_NAME, written.error().message, 1);
        }
        std::printf("%s\n", opt.out.c_str());
    }
    if (opt.validate && app.device().validation_messages() > 0) {
        return ink::tools::fail(GAME_NAME,
                                std::to_string(app.device().validation_messages()) +
                                    " validation messages (see above)",
                                1);
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App cli{"A hand-drawn game made with Inkwell.", GAME_NAME};
    cli.add_option("--scene", opt.scene, "scene to play: glTF 2.0 (.gltf, .glb) or a level (.json)")
        ->capture_default_str();
    cli.add_flag("--headless", opt.headless, "no window: render offscreen (CI, tests)");
    cli.add_option("--frames", opt.frames,
                   "stop after N frames (default: when the window closes; headless: 1)")
        ->check(ink::tools::number_in({0, 100000000, true}));
    cli.add_option("--out", opt.out, "headless: write the last frame to this image (.png)");
    ink::tools::add_size_options(cli, opt.width, opt.height, "window");
    ink::tools::add_validate_flag(cli, opt.validate);
    ink::tools::add_device_option(cli, opt.device);
    if (auto code = ink::tools::parse_cli(cli, argc, argv)) {
        return *code;
    }
    if (!opt.out.empty() && !opt.headless) {
        return ink::tools::fail(GAME_NAME, "--out: needs --headless");
    }
    if (!opt.out.empty()) {
        if (auto w = ink::tools::check_writable(opt.out); !w) {
            return ink::tools::fail(GAME_NAME, w.error().message);
        }
    }
    return run(opt);
}
