// Untrusted input must not exhaust the stack or memory, and nothing from tinygltf may escape:
// deep JSON, huge declared sizes, tinygltf's exceptions, and images tinygltf must not decode.
#include "tinygltf_bridge.hpp"

#include <ink/assets/gltf_loader.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

namespace {

using namespace ink;
using namespace ink::assets;
using namespace ink::assets::fixtures;

GltfWriter triangle() {
    GltfWriter w;
    const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    w.node({{"mesh", w.mesh({{"attributes", {{"POSITION", pos}}}})}});
    w.scene({0});
    return w;
}

std::string read_text(const fs::path& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string nested(int depth) {
    return std::string(static_cast<std::size_t>(depth), '[') +
           std::string(static_cast<std::size_t>(depth), ']');
}

void expect_refused(const Result<Model>& model, const std::string& fragment) {
    ASSERT_FALSE(model);
    EXPECT_EQ(model.error().exit_code(), 2);
    EXPECT_NE(model.error().message.find(fragment), std::string::npos) << model.error().message;
}

TEST(Limits, DeepJsonIsRefusedBeforeAnyParser) {
    TempDir dir;
    const std::string base = read_text(triangle().write_gltf(dir.path(), "base"));
    std::string json = base;
    json.insert(json.rfind('}'), ",\"extras\":" + nested(20000)); // overflows tinygltf's stack
    write_text(dir / "deep.gltf", json);
    expect_refused(load_gltf(dir / "deep.gltf"), "nested deeper than 256");

    write_file(dir / "deep.glb", make_glb(json, {}));
    expect_refused(load_gltf(dir / "deep.glb"), "nested deeper than 256");

    std::string fine = base;
    fine.insert(fine.rfind('}'), ",\"extras\":" + nested(200));
    write_text(dir / "fine.gltf", fine);
    Result<Model> model = load_gltf(dir / "fine.gltf");
    EXPECT_TRUE(model) << "200 levels are within the default limit: " << model.error().message;
}

TEST(Limits, ManyObjectsAreRefusedBeforeTinygltfBuildsThem) {
    TempDir dir;
    // 200,000 empty materials: 600 KB of JSON, ~430 MB of tinygltf::Material.
    std::string json = R"({"asset":{"version":"2.0"},"materials":[{})";
    for (int i = 1; i < 200000; ++i) {
        json += ",{}";
    }
    json += "]}";
    write_text(dir / "many.gltf", json);
    expect_refused(load_gltf(dir / "many.gltf"), "too many objects");

    LoadOptions few;
    few.max_json_values = 1000;
    expect_refused(load_gltf(dir / "many.gltf", few), "values");
}

TEST(Limits, DeclaredSizesAreCheckedBeforeAllocating) {
    TempDir dir;
    GltfWriter w = triangle();
    nlohmann::json doc = w.doc;
    doc["buffers"] = nlohmann::json::array({{{"byteLength", 3ull << 30}, {"uri", "big.bin"}}});
    write_text(dir / "big.gltf", doc.dump());
    write_file(dir / "big.bin", w.bin);
    std::vector<fs::path> opened;
    LoadOptions options;
    options.on_open = [&](const fs::path& p) { opened.push_back(p); };
    expect_refused(load_gltf(dir / "big.gltf", options), "buffer limit");
    EXPECT_EQ(opened.size(), 1u) << "big.bin was never read";

    // An accessor without a bufferView is zeros we would allocate.
    GltfWriter zeros = triangle();
    zeros.doc["accessors"][0].erase("bufferView");
    zeros.doc["accessors"][0]["count"] = 1ull << 40;
    expect_refused(load_gltf(zeros.write_gltf(dir.path(), "zeros")), "/accessors/0/count");

    LoadOptions json_limit;
    json_limit.max_json_bytes = 100;
    expect_refused(load_gltf(triangle().write_gltf(dir.path(), "embedded"), json_limit),
                   "bytes of JSON");

    LoadOptions tiny;
    tiny.max_file_bytes = 64;
    expect_refused(load_gltf(triangle().write_gltf(dir.path(), "small"), tiny), "limit");
    LoadOptions no_mesh_memory;
    no_mesh_memory.max_mesh_bytes = 100;
    expect_refused(load_gltf(dir / "small.gltf", no_mesh_memory), "max_mesh_bytes");
}

TEST(Limits, TinygltfExceptionsNeverEscape) {
    // buffers[0].byteLength 0 with a BIN chunk: tinygltf 2.7.0 throws std::out_of_range from
    // buffer.data.at(0). The loader refuses it first; the bridge must also survive it alone.
    TempDir dir;
    const std::string json = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":0}]})";
    const std::vector<std::uint8_t> bin = {1, 2, 3, 4};
    const auto glb = make_glb(json, bin);
    write_file(dir / "zero.glb", glb);
    expect_refused(load_gltf(dir / "zero.glb"), "/buffers/0/byteLength");

    auto jail = detail::FolderJail::create(dir.path());
    ASSERT_TRUE(jail);
    detail::Diagnostics diag("zero.glb");
    std::optional<detail::ParsedGltf> parsed = detail::parse_glb_stream(glb, *jail, {}, diag);
    EXPECT_FALSE(parsed);
    ASSERT_TRUE(diag.failed());
    EXPECT_NE(diag.to_error().message.find("tinygltf: threw"), std::string::npos)
        << diag.to_error().message;
}

TEST(Limits, DirectoryAndNulUrisDoNotReachTinygltfsReader) {
    // With its default callbacks tinygltf 2.7.0 throws std::bad_alloc reading a directory or a
    // %00 name (tinygltf's own tests/issue-416.gltf). Through the loader: a clean refusal.
    TempDir dir;
    fs::create_directory(dir / "folder");
    for (const std::string uri : {"folder", "%00", "folder%00.bin"}) {
        GltfWriter w = triangle();
        nlohmann::json doc = w.doc;
        doc["buffers"] = nlohmann::json::array({{{"byteLength", w.bin.size()}, {"uri", uri}}});
        write_text(dir / "d.gltf", doc.dump());
        expect_refused(load_gltf(dir / "d.gltf"), "/buffers/0/uri");

        // The bridge alone (no pre-checks): our callbacks refuse, tinygltf reports, no throw.
        auto jail = detail::FolderJail::create(dir.path());
        detail::Diagnostics diag("d.gltf");
        const std::string text = doc.dump();
        EXPECT_FALSE(detail::parse_gltf_json(text, *jail, {}, diag)) << uri;
        EXPECT_TRUE(diag.failed());
    }
    // The issue-416 shape with a valid version: the odd image URI is just a missing texture.
    write_text(dir / "416.gltf", R"({"images":[{"uri":"%!QAAAQAAA5"}],"asset":{"version":"2.0"}})");
    Result<Model> model = load_gltf(dir / "416.gltf");
    ASSERT_TRUE(model) << model.error().message;
    EXPECT_FALSE(model->warnings.empty());
}

TEST(Limits, TinygltfNeverDecodesImages) {
    // An image whose bufferView runs past its buffer: tinygltf's stb decoder would read past
    // the heap allocation. The loader refuses the range...
    TempDir dir;
    GltfWriter w = triangle();
    const auto png = make_png(4, 4);
    const int image = w.image(png);
    w.doc["materials"] = nlohmann::json::array();
    w.textured_material(image);
    const auto view = static_cast<std::size_t>(w.doc["images"][0]["bufferView"].get<int>());
    GltfWriter past = w;
    past.doc["bufferViews"][view]["byteLength"] = png.size() + 4096;
    expect_refused(load_gltf(past.write_gltf(dir.path(), "past")),
                   "/bufferViews/" + std::to_string(view));

    // ...and even for a valid one, tinygltf hands the bytes to our no-op loader undecoded.
    auto jail = detail::FolderJail::create(dir.path());
    detail::Diagnostics diag("in.gltf");
    const fs::path file = w.write_gltf(dir.path(), "in");
    const std::string json = read_text(file);
    std::optional<detail::ParsedGltf> parsed = detail::parse_gltf_json(json, *jail, {}, diag);
    ASSERT_TRUE(parsed) << diag.to_error().message;
    ASSERT_EQ(parsed->model.images.size(), 1u);
    EXPECT_TRUE(parsed->model.images[0].image.empty());
    EXPECT_EQ(parsed->model.images[0].component, -1); // stb would have set 4

    // The loader decodes it itself, after the range checks.
    Result<Model> model = load_gltf(file);
    ASSERT_TRUE(model) << model.error().message;
    ASSERT_EQ(model->images.size(), 1u);
    EXPECT_EQ(model->images[0].width, 4u);
}

TEST(Limits, ImageBombRefusesTheWholeFile) {
    TempDir dir;
    GltfWriter w = triangle();
    w.textured_material(w.image(png_bomb()));
    w.doc["meshes"][0]["primitives"][0]["material"] = 0;
    expect_refused(load_gltf(w.write_glb(dir.path(), "bomb")), "/images/0");

    // The same bomb as a file beside the model, and as an image no material uses.
    write_file(dir / "bomb.png", png_bomb());
    for (const bool used : {true, false}) {
        GltfWriter u = triangle();
        u.doc["images"] = nlohmann::json::array({{{"uri", "bomb.png"}}});
        if (used) {
            u.doc["textures"] = nlohmann::json::array({{{"source", 0}}});
            u.doc["materials"] = nlohmann::json::array(
                {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
        }
        expect_refused(load_gltf(u.write_gltf(dir.path(), "uri_bomb")), "/images/0");
    }
}

TEST(Limits, OtherImageFormatsAndBrokenImagesDropOnlyTheTexture) {
    TempDir dir;
    const std::vector<std::vector<std::uint8_t>> images = {
        {'B', 'M', 0x46, 0, 0, 0, 0, 0, 0, 0, 0x36, 0, 0, 0, 0x28, 0, 0, 0}, // BMP
        {'I', 'I', 42, 0, 8, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},               // TIFF
        {0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 4, 0, 32, 8},             // TGA
        [] {
            auto png = make_png(8, 8);
            png.resize(png.size() - 20); // truncated in IDAT
            return png;
        }(),
    };
    for (const auto& bytes : images) {
        GltfWriter w = triangle();
        w.textured_material(w.image(bytes, "image/png")); // the MIME type lies
        w.doc["meshes"][0]["primitives"][0]["material"] = 0;
        Result<Model> model = load_gltf(w.write_gltf(dir.path(), "odd"));
        ASSERT_TRUE(model) << model.error().message;
        ASSERT_EQ(model->materials.size(), 1u);
        EXPECT_EQ(model->materials[0].base_color_image, -1);
        EXPECT_TRUE(model->images.empty());
        bool warned = false;
        for (const std::string& warning : model->warnings) {
            warned = warned || warning.find("texture dropped") != std::string::npos;
        }
        EXPECT_TRUE(warned);
    }
}

} // namespace
