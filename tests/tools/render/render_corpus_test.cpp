// inkwell-render --scene over the corpora, as a user runs it: the glTF-Validator files the issue
// lists are refused with exit code 2, the valid ones render with exit code 0, and the real models
// (../shared/corpus/models, Debian's assimp glTF2 samples) give pictures that show the model.
#include <ink/test/gltf_corpus.hpp>
#include <ink/test/rgba_image.hpp>
#include <ink/test/tool_process.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ink::test::Expectation;

const fs::path TOOL = ink::test::tool_path("inkwell-render");

ink::test::ToolResult render(const fs::path& scene, const fs::path& out,
                             const std::string& size = "48 32") {
    const auto space = size.find(' ');
    // The tool must return by itself within 10 s; `timeout` only turns a hang into a failure.
    return ink::test::run_tool("timeout",
                               "-s KILL 20 " + TOOL.string() + " --scene '" + scene.string() +
                                   "' --width " + size.substr(0, space) + " --height " +
                                   size.substr(space + 1) + " --out '" + out.string() + "'",
                               "INK_LOG_LEVEL=warn");
}

void validator_files(Expectation wanted) {
    const fs::path root = ink::test::corpus_dir() / "gltf-validator" / "test";
    if (!fs::is_directory(root)) {
        GTEST_SKIP() << "no glTF-Validator corpus at " << root;
    }
    std::size_t checked = 0;
    const fs::path out =
        ink::test::unique_temp(wanted == Expectation::Refuse ? "refused.png" : "valid.png");
    for (const fs::path& asset : ink::test::gltf_files(root)) {
        std::string codes;
        if (ink::test::validator_expectation(asset, &codes) != wanted) {
            continue;
        }
        ++checked;
        fs::remove(out);
        const ink::test::ToolResult r = render(asset, out);
        if (wanted == Expectation::Refuse) {
            EXPECT_EQ(r.code, 2) << asset << " (" << codes << "): " << r.all();
            EXPECT_FALSE(fs::exists(out)) << asset << ": a refused scene writes no image";
            // One line naming the file.
            EXPECT_NE(r.all().find(asset.filename().string()), std::string::npos)
                << asset << ": " << r.all();
        } else {
            EXPECT_EQ(r.code, 0) << asset << ": " << r.all();
            EXPECT_TRUE(fs::exists(out)) << asset;
        }
        EXPECT_LT(r.seconds, 10.0) << asset << " took " << r.seconds << " s";
    }
    fs::remove(out);
    EXPECT_GT(checked, wanted == Expectation::Refuse ? 30u : 90u) << "corpus smaller than known";
}

TEST(RenderCorpus, ValidatorFilesWithListedErrorsExitWithTwo) {
    validator_files(Expectation::Refuse);
}

TEST(RenderCorpus, ValidValidatorFilesRenderWithZero) {
    validator_files(Expectation::Load);
}

// A picture shows the model: enough pixels differ from the background and they are not all
// one colour.
void expect_shows_model(const fs::path& model, const fs::path& png) {
    const ink::test::RgbaImage img = ink::test::load_rgba(png);
    ASSERT_GT(img.width, 0) << model << ": no image";
    const std::vector<std::uint8_t>& px = img.rgba;
    std::size_t covered = 0;
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i < px.size(); i += 4) {
        if (px[i] != 255 || px[i + 1] != 255 || px[i + 2] != 255) {
            ++covered;
            colours.insert(px[i] | (px[i + 1] << 8) | (px[i + 2] << 16));
        }
    }
    const std::size_t total = px.size() / 4;
    EXPECT_GT(covered, total / 100) << model << ": the model is (almost) not in the picture";
    EXPECT_GT(colours.size(), 8u) << model << ": the model is one flat colour";
}

TEST(RenderCorpus, RealModelsRenderPicturesThatShowThem) {
    const fs::path root = ink::test::corpus_dir() / "models";
    if (!fs::is_directory(root)) {
        GTEST_SKIP() << "no model corpus at " << root;
    }
    std::size_t models = 0;
    for (const fs::path& model : ink::test::gltf_files(root)) {
        ++models;
        const fs::path out = ink::test::unique_temp("model.png");
        const ink::test::ToolResult r = render(model, out, "320 180");
        EXPECT_EQ(r.code, 0) << model << ": " << r.all();
        if (r.code == 0) {
            expect_shows_model(model, out);
        }
        fs::remove(out);
    }
    EXPECT_GE(models, 15u);
}

TEST(RenderCorpus, AssimpSampleModelsRenderPicturesThatShowThemOrAreRefused) {
    const fs::path root = ink::test::assimp_gltf_dir();
    if (!fs::is_directory(root)) {
        GTEST_SKIP() << "no assimp glTF2 models at " << root << " (assimp-testmodels)";
    }
    std::size_t rendered = 0;
    for (const fs::path& model : ink::test::gltf_files(root)) {
        const fs::path out = ink::test::unique_temp("assimp.png");
        fs::remove(out);
        const ink::test::ToolResult r = render(model, out, "160 90");
        // Broken samples (IndexOutOfRange, SchemaFailures, Draco, ...) are refused with 2;
        // nothing may crash, hang or exit with anything else.
        EXPECT_TRUE(r.code == 0 || r.code == 2) << model << " exited " << r.code << ": " << r.all();
        // A valid file with nothing drawable (points and lines only, no scene nodes, every
        // primitive dropped for NaN) renders the background and says so; the others show.
        if (r.code == 0 && r.all().find("draws nothing") == std::string::npos) {
            ++rendered;
            expect_shows_model(model, out);
        }
        fs::remove(out);
    }
    EXPECT_GT(rendered, 20u);
}

} // namespace
