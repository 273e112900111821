// libFuzzer target over everything a glTF file goes through before the GPU: the GLB container,
// the JSON pre-pass, tinygltf, Inkwell's validation, mesh/material/node building, the nodes'
// extras.inkwell looks (the one style parser, with the built-in styles) and the import into the
// ECS. Built by scripts/fuzz (clang, ASan + UBSan); seeded from ../shared/corpus.
// docs/fuzzing.md.
#include <ink/app/level.hpp>
#include <ink/assets/gltf_loader.hpp>
#include <ink/assets/scene_import.hpp>
#include <ink/core/log.hpp>
#include <ink/ecs/world.hpp>
#include <ink/scene/hierarchy.hpp>
#include <ink/scene/transform_system.hpp>
#include <ink/styles/builtin.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

// One folder per fuzzing process; each input is written to the same file in it (the loader
// reads files: the jail, the size limits and the GLB detection are part of what is tested).
const fs::path& input_path() {
    static const fs::path path = [] {
        const fs::path dir =
            fs::temp_directory_path() / ("inkwell-fuzz-" + std::to_string(::getpid()));
        fs::create_directories(dir);
        return dir / "input.gltf";
    }();
    return path;
}

// The built-in styles, registered once: the parser of nodes' extras.inkwell reads them.
const ink::render::StyleLibrary& styles() {
    static const ink::render::StyleLibrary* library = [] {
        auto* l = new ink::render::StyleLibrary();
        if (!ink::styles::add_builtin_styles(*l).ok()) {
            __builtin_trap();
        }
        return l;
    }();
    return *library;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
    // The loader logs every warning; a log line per input would cost more than the input.
    ink::log::set_level(ink::log::Level::Off);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const fs::path& path = input_path();
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
    } else {
        return 0;
    }
    ink::assets::LoadOptions options;
    // Small limits keep each run fast and under libFuzzer's memory limit; the checks are the
    // same at any size.
    options.max_file_bytes = 4u << 20;
    options.max_buffer_bytes = 4u << 20;
    options.max_mesh_bytes = 16u << 20;
    options.max_image_side = 512;
    options.max_image_bytes = 1u << 20;
    ink::Result<ink::assets::Model> model = ink::assets::load_gltf(path, options);
    if (!model) {
        // Refusals are one line naming the file.
        if (model.error().message.find('\n') != std::string::npos ||
            model.error().message.rfind(path.string(), 0) != 0) {
            std::fprintf(stderr, "refusal is not one line naming the file: %s\n",
                         model.error().message.c_str());
            __builtin_trap();
        }
        return 0;
    }
    // Looks from extras: a refusal is an error value, never a crash; both policies for styles
    // no plugin registered.
    for (const auto unknown : {ink::app::UnknownStyle::Refuse, ink::app::UnknownStyle::Plain}) {
        std::vector<std::string> warnings;
        (void)ink::app::parse_node_looks(styles(), *model, "fuzz.gltf", warnings, unknown);
    }
    std::vector<ink::MeshHandle> meshes;
    for (std::uint32_t i = 0; i < model->meshes.size(); ++i) {
        meshes.push_back(ink::MeshHandle{i, 1});
    }
    std::vector<ink::MaterialHandle> materials;
    for (std::uint32_t i = 0; i < model->materials.size(); ++i) {
        materials.push_back(ink::MaterialHandle{i, 1});
    }
    ink::ecs::World world;
    ink::scene::install_hierarchy_hooks(world);
    auto imported =
        ink::assets::import_scene(world, *model, {meshes, materials, ink::MaterialHandle{999, 1}});
    if (imported) {
        ink::scene::propagate_transforms(world);
        ink::scene::destroy_recursive(world, imported->root);
    }
    return 0;
}
