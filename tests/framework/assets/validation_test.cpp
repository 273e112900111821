// Inkwell's own validation, one generated file per rule (the validator corpus repeats these on
// real files in corpus_test.cpp): every refusal is exit code 2 and names the JSON path.
#include <ink/assets/gltf_loader.hpp>
#include <ink/test/gltf_corpus.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace {

using namespace ink;
using namespace ink::assets;
using namespace ink::assets::fixtures;
using nlohmann::json;

class Validation : public ::testing::Test {
  protected:
    // One triangle drawn by one node, with 16-bit indices.
    GltfWriter triangle() {
        GltfWriter w;
        const int pos = w.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
        const int idx = w.indices({0, 1, 2}, USHORT);
        w.node({{"mesh", w.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}})}});
        w.scene({0});
        return w;
    }

    Result<Model> load(const GltfWriter& w, bool glb = false) {
        return glb ? load_gltf(w.write_glb(dir.path(), "v"))
                   : load_gltf(w.write_gltf(dir.path(), "v"));
    }

    void expect_refused(const Result<Model>& model, const std::string& fragment) {
        ASSERT_FALSE(model) << "expected a refusal mentioning " << fragment;
        EXPECT_EQ(model.error().exit_code(), 2);
        EXPECT_NE(model.error().message.find(fragment), std::string::npos) << model.error().message;
        EXPECT_EQ(model.error().message.find('\n'), std::string::npos) << "one line";
    }

    TempDir dir;
};

TEST_F(Validation, TheTriangleItselfLoads) {
    Result<Model> model = load(triangle());
    ASSERT_TRUE(model) << model.error().message;
    EXPECT_EQ(model->triangle_count, 1u);
    Result<Model> glb = load(triangle(), true);
    ASSERT_TRUE(glb) << glb.error().message;
}

TEST_F(Validation, AccessorTooLongNamesCountStrideAndView) {
    GltfWriter w = triangle();
    w.doc["accessors"][0]["count"] = 9000;
    Result<Model> model = load(w);
    expect_refused(model, "/accessors/0: count 9000 × stride 12 exceeds bufferView 0 (length 36)");
    EXPECT_TRUE(model.error().message.starts_with((dir / "v.gltf").string() + ": "));
}

TEST_F(Validation, ByteStrideRules) {
    GltfWriter small = triangle();
    small.doc["bufferViews"][0]["byteStride"] = 8; // VEC3 FLOAT needs 12
    expect_refused(load(small), "larger than byteStride 8");

    GltfWriter big = triangle();
    big.doc["bufferViews"][0]["byteStride"] = 252; // longer than the whole view
    expect_refused(load(big), "/bufferViews/0/byteStride");

    GltfWriter indices = triangle();
    indices.doc["bufferViews"][1]["byteStride"] = 4; // index views must be packed
    expect_refused(load(indices), "/bufferViews/1/byteStride");
}

TEST_F(Validation, BufferViewAndBufferLengths) {
    GltfWriter view = triangle();
    view.doc["bufferViews"][1]["byteLength"] = 400;
    expect_refused(load(view), "/bufferViews/1: byteOffset 36 + byteLength 400 exceeds buffer 0");

    GltfWriter w = triangle();
    const fs::path file = w.write_gltf(dir.path(), "len");
    json doc = json::parse(std::ifstream(file));
    doc["buffers"][0]["byteLength"] = w.bin.size() + 8; // the data: URI holds fewer bytes
    write_text(file, doc.dump());
    expect_refused(load_gltf(file), "/buffers/0: data: URI holds");

    GltfWriter glb = triangle();
    json d = glb.doc;
    d["buffers"] = json::array({{{"byteLength", glb.bin.size() + 100}}});
    write_file(dir / "long.glb", make_glb(d.dump(), glb.bin));
    expect_refused(load_gltf(dir / "long.glb"), "exceeds the BIN chunk");
}

TEST_F(Validation, GlbContainer) {
    GltfWriter w = triangle();
    json d = w.doc;
    d["buffers"] = json::array({{{"byteLength", w.bin.size()}}});
    const auto good = make_glb(d.dump(), w.bin);
    write_file(dir / "good.glb", good);
    ASSERT_TRUE(load_gltf(dir / "good.glb"));

    auto patched = [&](std::size_t at, std::uint32_t value) {
        auto bytes = good;
        for (int i = 0; i < 4; ++i) {
            bytes[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(value >> (8 * i));
        }
        return bytes;
    };
    const std::vector<std::pair<std::vector<std::uint8_t>, std::string>> cases = {
        {{'g', 'l', 'T'}, "header"},
        {patched(4, 1), "container version 1"},
        {patched(8, static_cast<std::uint32_t>(good.size() + 4)), "declared length"},
        {patched(12, 3), "not a multiple of 4"},
        {patched(16, 0x004E4942), "first chunk must be JSON"},
        {patched(12, 0x7ffffff0), "runs past the file end"},
    };
    for (const auto& [bytes, fragment] : cases) {
        write_file(dir / "bad.glb", bytes);
        expect_refused(load_gltf(dir / "bad.glb"), fragment);
    }
}

TEST_F(Validation, JsonSyntaxBomAndVersion) {
    write_text(dir / "syntax.gltf", R"({"asset":{"version":"2.0"},)");
    expect_refused(load_gltf(dir / "syntax.gltf"), "invalid JSON");
    write_text(dir / "bom.gltf", "\xEF\xBB\xBF{\"asset\":{\"version\":\"2.0\"}}");
    expect_refused(load_gltf(dir / "bom.gltf"), "byte order mark");
    write_text(dir / "v1.gltf", R"({"asset":{"version":"1.0"}})");
    expect_refused(load_gltf(dir / "v1.gltf"), "/asset/version");
    write_text(dir / "v21.gltf", R"({"asset":{"version":"2.1","minVersion":"2.1"}})");
    EXPECT_TRUE(load_gltf(dir / "v21.gltf")) << "minor versions are forward compatible";
    write_text(
        dir / "draco.gltf",
        R"({"asset":{"version":"2.0"},"extensionsRequired":["KHR_draco_mesh_compression"]})");
    Result<Model> draco = load_gltf(dir / "draco.gltf");
    expect_refused(draco, "KHR_draco_mesh_compression");
    EXPECT_EQ(draco.error().kind, ErrorKind::Unsupported);
}

TEST_F(Validation, AttributeAndIndexFormats) {
    GltfWriter position = triangle();
    position.doc["accessors"][0]["type"] = "VEC2"; // POSITION must be VEC3 FLOAT
    position.doc["accessors"][0]["count"] = 4;
    expect_refused(load(position), "/meshes/0/primitives/0/attributes/POSITION");

    GltfWriter indices = triangle();
    indices.doc["accessors"][1]["componentType"] = 5122; // SHORT indices are not allowed
    expect_refused(load(indices), "/meshes/0/primitives/0/indices");

    GltfWriter normalized = triangle();
    normalized.doc["accessors"][0]["normalized"] = true; // floats cannot be normalized
    expect_refused(load(normalized), "/accessors/0/normalized");

    GltfWriter unequal = triangle();
    const int normals = unequal.normals({{0, 0, 1}, {0, 0, 1}});
    unequal.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = normals;
    expect_refused(load(unequal), "differs from");
}

TEST_F(Validation, IndexValues) {
    GltfWriter oob;
    const int pos = oob.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int idx = oob.indices({0, 1, 3}, USHORT);
    oob.node({{"mesh", oob.mesh({{"attributes", {{"POSITION", pos}}}, {"indices", idx}})}});
    expect_refused(load(oob), "index 3 at 2 is not below the vertex count 3");

    GltfWriter restart;
    std::vector<glm::vec3> many(256, glm::vec3(0.0f));
    many[1] = {1, 0, 0};
    const int p2 = restart.positions(many);
    const int i2 = restart.indices({0, 1, 255}, UBYTE);
    restart.node({{"mesh", restart.mesh({{"attributes", {{"POSITION", p2}}}, {"indices", i2}})}});
    expect_refused(load(restart), "primitive restart");
}

TEST_F(Validation, SparseAccessors) {
    GltfWriter w = triangle();
    const std::vector<std::uint8_t> where = {2, 0, 0, 0};
    const std::vector<glm::vec3> values = {{5, 5, 5}};
    const int iv = w.view(where);
    const int vv = w.view({reinterpret_cast<const std::uint8_t*>(values.data()), 12});
    w.doc["accessors"][0]["sparse"] = {{"count", 1},
                                       {"indices", {{"bufferView", iv}, {"componentType", UINT}}},
                                       {"values", {{"bufferView", vv}}}};
    Result<Model> model = load(w);
    ASSERT_TRUE(model) << model.error().message;
    EXPECT_EQ(model->meshes[0].vertices[2].position, glm::vec3(5, 5, 5)); // substituted

    GltfWriter count = w;
    count.doc["accessors"][0]["sparse"]["count"] = 4; // more than the accessor's 3
    expect_refused(load(count), "/accessors/0/sparse/count");

    GltfWriter index = w;
    index.bin[static_cast<std::size_t>(index.doc["bufferViews"][iv]["byteOffset"].get<int>())] = 7;
    expect_refused(load(index), "/accessors/0/sparse/indices");
}

TEST_F(Validation, NodeGraph) {
    GltfWriter loop = triangle();
    loop.doc["nodes"] = json::array({{{"children", {1}}}, {{"children", {0}}}});
    loop.doc["scenes"][0]["nodes"] = json::array();
    expect_refused(load(loop), "cycle");

    GltfWriter self = triangle();
    self.doc["nodes"][0]["children"] = {0};
    expect_refused(load(self), "own child");

    GltfWriter two_parents = triangle();
    two_parents.doc["nodes"] =
        json::array({{{"children", {2}}}, {{"children", {2}}}, json::object()});
    two_parents.doc["scenes"][0]["nodes"] = {0, 1};
    expect_refused(load(two_parents), "already has parent");

    GltfWriter not_root = triangle();
    not_root.doc["nodes"] = json::array({{{"children", {1}}}, json::object()});
    not_root.doc["scenes"][0]["nodes"] = {1};
    expect_refused(load(not_root), "/scenes/0/nodes/0");

    GltfWriter deep = triangle();
    deep.doc["nodes"] = json::array();
    for (int i = 0; i < 300; ++i) {
        deep.doc["nodes"].push_back(i + 1 < 300 ? json{{"children", {i + 1}}} : json::object());
    }
    expect_refused(load(deep), "deeper than 256");

    GltfWriter refs = triangle();
    refs.doc["nodes"][0]["mesh"] = 5;
    expect_refused(load(refs), "/nodes/0/mesh");
}

TEST_F(Validation, NonFiniteTransformsAreRefused) {
    // JSON has no NaN and an overflowing literal is a parse error; a double beyond float range
    // is finite in JSON but infinite once converted.
    GltfWriter w = triangle();
    const fs::path file = w.write_gltf(dir.path(), "inf");
    const std::string text = json::parse(std::ifstream(file)).dump();
    const std::string node = "\"nodes\":[{";
    for (const auto& [value, fragment] : std::vector<std::pair<std::string, std::string>>{
             {"1e999", "number overflow"}, {"1e300", "/nodes/0/translation"}}) {
        std::string patched = text;
        patched.insert(patched.find(node) + node.size(), "\"translation\":[" + value + ",0,0],");
        write_text(file, patched);
        expect_refused(load_gltf(file), fragment);
    }
    // Finite per node, infinite in world space: the product of two huge scales.
    GltfWriter chain = triangle();
    chain.doc["nodes"] = json::array({{{"children", {1}}, {"scale", {1e30, 1e30, 1e30}}},
                                      {{"mesh", 0}, {"scale", {1e30, 1e30, 1e30}}}});
    expect_refused(load(chain), "infinity");
}

// Issue 13: quantized attribute formats need KHR_mesh_quantization declared, and even then only
// the formats it lists (no unsigned normals, no non-normalized normals).
TEST_F(Validation, QuantizedFormatsFollowKhrMeshQuantization) {
    auto quantized = [&](int component, bool normalized, const char* attribute) {
        GltfWriter w = triangle();
        const std::vector<std::uint8_t> zeros(3 * 8, 0);
        const int a = w.accessor(w.view(zeros, 8), component, 3, "VEC3", 0, normalized);
        w.doc["accessors"][a]["min"] = {0, 0, 0};
        w.doc["accessors"][a]["max"] = {0, 0, 0};
        w.doc["meshes"][0]["primitives"][0]["attributes"][attribute] = a;
        return w;
    };
    GltfWriter undeclared = quantized(SHORT, false, "POSITION");
    expect_refused(load(undeclared), "KHR_mesh_quantization");
    GltfWriter declared = quantized(SHORT, false, "POSITION");
    declared.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    declared.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
    EXPECT_TRUE(load(declared)) << "SHORT positions are quantized, not invalid";
    GltfWriter unsigned_normals = quantized(USHORT, true, "NORMAL");
    unsigned_normals.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    expect_refused(load(unsigned_normals), "/meshes/0/primitives/0/attributes/NORMAL");
    GltfWriter integer_normals = quantized(SHORT, false, "NORMAL");
    integer_normals.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
    expect_refused(load(integer_normals), "/meshes/0/primitives/0/attributes/NORMAL");
}

// Issue 13: a node matrix that is NaN or infinite once decomposed (finite numbers whose squares
// overflow) is an error naming the node, also on a node that draws nothing.
TEST_F(Validation, MatrixThatDecomposesToNanNamesTheNode) {
    GltfWriter w = triangle();
    w.doc["nodes"].push_back(
        {{"name", "huge"},
         {"matrix", {3e38, 3e38, 0, 0, 3e38, 3e38, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}});
    w.doc["scenes"][0]["nodes"] = {0, 1};
    expect_refused(load(w), "/nodes/1/matrix: node \"huge\"");
}

// Issue 13: a `scene` index that does not exist is an error, not "showing every root node".
TEST_F(Validation, MissingDefaultSceneIsRefused) {
    GltfWriter w = triangle();
    w.doc["scene"] = 3;
    expect_refused(load(w), "/scene: scene 3 does not exist");
}

// Issue 13: a GLB buffer after the first with no uri is a placeholder (glTF-Validator's
// valid_placeholder.glb): refused only when a bufferView uses it.
TEST_F(Validation, UnusedPlaceholderBufferIsAccepted) {
    GltfWriter w = triangle();
    json d = w.doc;
    d["buffers"] = json::array({{{"byteLength", w.bin.size()}}, {{"byteLength", 1024}}});
    write_file(dir / "placeholder.glb", make_glb(d.dump(), w.bin));
    Result<Model> model = load_gltf(dir / "placeholder.glb");
    ASSERT_TRUE(model) << model.error().message;
    EXPECT_EQ(model->triangle_count, 1u);
    d["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 16}});
    write_file(dir / "used.glb", make_glb(d.dump(), w.bin));
    expect_refused(load_gltf(dir / "used.glb"), "/buffers/1: no uri");
}

// The corpus rules' list of supported extensions is the loader's: a file requiring each loads.
TEST_F(Validation, EverySupportedExtensionMayBeRequired) {
    for (std::string_view name : test::SUPPORTED_EXTENSIONS) {
        GltfWriter w = triangle();
        w.doc["extensionsUsed"] = {std::string(name)};
        w.doc["extensionsRequired"] = {std::string(name)};
        Result<Model> model = load(w);
        EXPECT_TRUE(model) << name << ": " << (model ? "" : model.error().message);
    }
}

} // namespace
