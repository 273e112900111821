// inkwell-render: renders one frame of a built-in mesh or a scene file to an image.
#include <ink/core/log.hpp>
#include <ink/core/malloc_tuning.hpp>
#include <ink/gpu/device.hpp>
#include <ink/gpu/presenter.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/procedural.hpp>
#include <ink/render/renderer.hpp>
#include <ink/styles/builtin.hpp>
#include <ink/tools/cli.hpp>
#include <ink/tools/image_file.hpp>

#include <glm/gtc/matrix_inverse.hpp>

#include <cstdio>
#include <string>

namespace {

constexpr const char* TOOL = "inkwell-render";

struct Options {
    std::string scene;
    std::string mesh;
    std::string style = "plain";
    int shades = 4;
    std::string outline = "none";
    std::uint32_t width = 1280;
    std::uint32_t height = 720;
    bool hud = false;
    std::string out = "inkwell.png";
    bool validate = false;
    std::string device;
    float falloff_k = 10000.0f;
};

std::vector<ink::render::GpuLight> default_lights(const glm::vec3& lo, const glm::vec3& hi,
                                                  float k) {
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    ink::render::GpuLight key;
    key.position = glm::vec4(centre + glm::vec3(-2.5f, 3.0f, 3.5f) * radius, 1.0f);
    key.diffuse = glm::vec4(0.95f, 0.92f, 0.85f, k);
    key.specular = glm::vec4(0.5f, 0.5f, 0.5f, 0.0f);
    key.ambient = glm::vec4(0.04f, 0.04f, 0.05f, 1.0f);
    ink::render::GpuLight fill;
    fill.position = glm::vec4(0.0f, 0.0f, 0.0f, 0.0f); // directional
    fill.direction = glm::vec4(glm::normalize(glm::vec3(0.6f, -0.2f, -0.5f)), 0.0f);
    fill.diffuse = glm::vec4(0.12f, 0.13f, 0.16f, k);
    fill.specular = glm::vec4(0.0f);
    fill.ambient = glm::vec4(0.02f, 0.02f, 0.02f, 1.0f);
    return {key, fill};
}

int run(const Options& opt) {
    if (opt.outline != "none") {
        return ink::tools::fail(TOOL, "--outline " + opt.outline +
                                          ": outlines are not built yet (only 'none')");
    }
    if (!opt.scene.empty()) {
        return ink::tools::fail(TOOL, "--scene: the glTF loader is not built yet; use --mesh");
    }
    if (opt.hud) {
        return ink::tools::fail(TOOL, "--hud: the HUD is not built yet");
    }
    if (auto w = ink::tools::check_writable(opt.out); !w) {
        return ink::tools::fail(TOOL, w.error().message);
    }
    auto mesh = ink::render::make_named_mesh(opt.mesh.empty() ? "torus" : opt.mesh);
    if (!mesh) {
        return ink::tools::fail(TOOL, "--mesh " + opt.mesh + ": unknown (sphere|torus|cube|plane)");
    }

    ink::tune_malloc();
    ink::gpu::DeviceOptions device_options;
    device_options.validation = opt.validate;
    device_options.device = opt.device;
    auto device = ink::gpu::Device::create(device_options);
    if (!device) {
        return ink::tools::fail(TOOL, device.error().message, device.error().exit_code());
    }
    ink::gpu::Device& gpu = **device;
    ink::render::StyleLibrary styles;
    ink::styles::register_builtin_styles(styles);
    auto model = styles.model_named(opt.style);
    if (!model) {
        std::string known;
        for (const auto& n : styles.names()) {
            known += (known.empty() ? "" : "|") + n;
        }
        return ink::tools::fail(TOOL, "--style " + opt.style + ": unknown (" + known + ")");
    }

    int code = 0;
    {
        ink::render::Renderer renderer(gpu, styles);
        auto mesh_handle = renderer.add_mesh(*mesh);
        if (!mesh_handle) {
            return ink::tools::fail(TOOL, mesh_handle.error().message, 1);
        }
        ink::scene::MaterialData material;
        material.base_color = glm::vec4(0.85f, 0.32f, 0.22f, 1.0f);
        auto material_handle = renderer.add_material(material);
        if (!material_handle || !renderer.finish_uploads()) {
            return ink::tools::fail(TOOL, "cannot upload the mesh", 1);
        }

        ink::render::DrawList draws;
        ink::render::ObjectData object;
        object.base_color = material.base_color;
        object.style = {static_cast<float>(opt.shades), 0.12f, 3.0f, 1.0f};
        object.ids = {1u, ink::render::OBJECT_HAS_UV, 0u, 0u};
        ink::render::DrawItem item;
        item.key.model = static_cast<std::uint8_t>(*model);
        item.mesh = *mesh_handle;
        item.material = *material_handle;
        item.object = draws.add_object(object);
        draws.items.push_back(item);
        draws.sort();

        const float aspect = static_cast<float>(opt.width) / static_cast<float>(opt.height);
        ink::render::FrameInput input;
        input.view = ink::render::frame_bounds(mesh->bounds_min, mesh->bounds_max, aspect);
        auto lights = default_lights(mesh->bounds_min, mesh->bounds_max, opt.falloff_k);
        input.lights = lights;
        input.draws = &draws;

        const ink::render::PipelineKey keys[] = {item.key};
        if (auto warm = styles.prewarm(gpu, keys); !warm) {
            return ink::tools::fail(TOOL, warm.error().message, warm.error().exit_code());
        }
        ink::gpu::OffscreenPresenter presenter(gpu, {opt.width, opt.height});
        auto cmd = gpu.begin_frame();
        if (!cmd) {
            return ink::tools::fail(TOOL, cmd.error().message, 1);
        }
        auto target = presenter.acquire();
        if (auto r = renderer.record(**cmd, input, (*target)->image); !r) {
            gpu.abandon_frame();
            return ink::tools::fail(TOOL, r.error().message, r.error().exit_code());
        }
        presenter.request_readback();
        if (auto p = presenter.present(); !p) {
            return ink::tools::fail(TOOL, p.error().message, 1);
        }
        gpu.wait_idle();
        auto image = presenter.take_readback();
        if (!image) {
            return ink::tools::fail(TOOL, "frame readback did not complete", 1);
        }
        if (auto w = ink::tools::write_image_file(opt.out, *image); !w) {
            code = ink::tools::fail(TOOL, w.error().message, w.error().exit_code());
        }
    }
    if (opt.validate && gpu.validation_messages() > 0) {
        return ink::tools::fail(TOOL,
                                std::to_string(gpu.validation_messages()) +
                                    " validation messages (see above)",
                                1);
    }
    if (code == 0) {
        std::printf("%s\n", opt.out.c_str());
    }
    return code;
}

} // namespace

int main(int argc, char** argv) {
    Options opt;
    CLI::App app{"Renders one frame of a built-in mesh or a glTF scene to an image file.",
                 TOOL};
    auto* source = app.add_option_group("source");
    source->add_option("--scene", opt.scene, "glTF 2.0 scene (.gltf or .glb) to render");
    source->add_option("--mesh", opt.mesh, "built-in mesh: sphere, torus, cube, plane, knot or cylinder "
                                           "(default torus)")
        ->check(CLI::IsMember({"sphere", "torus", "cube", "plane", "knot", "cylinder"}));
    source->require_option(0, 1);
    app.add_option("--style", opt.style, "shading style (plain)")->capture_default_str();
    app.add_option("--shades", opt.shades, "n_s, shades per channel for cel styles")
        ->check(CLI::Range(1, 16))
        ->capture_default_str();
    app.add_option("--outline", opt.outline, "outline method: none (hull, edges, both: not built)")
        ->check(CLI::IsMember({"none", "hull", "edges", "both"}))
        ->capture_default_str();
    app.add_option("--width", opt.width, "image width in pixels")
        ->check(CLI::Range(1u, 16384u))
        ->capture_default_str();
    app.add_option("--height", opt.height, "image height in pixels")
        ->check(CLI::Range(1u, 16384u))
        ->capture_default_str();
    app.add_flag("--hud", opt.hud, "draw the statistics overlay (not built yet)");
    app.add_option("--out", opt.out, "output image (.png)")->capture_default_str();
    app.add_flag("--validate", opt.validate,
                 "enable the Vulkan validation layer; any warning or error fails the run");
    app.add_option("--device", opt.device,
                   "Vulkan device: cpu (lavapipe), gpu, or part of its name (env INK_DEVICE)");
    app.add_option("--falloff-k", opt.falloff_k, "k of the diffuse fall-off DFO = min(k/r^2, 1)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    if (auto code = ink::tools::parse_cli(app, argc, argv)) {
        return *code;
    }
    return run(opt);
}
