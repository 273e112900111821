// The known holes of Debian 12's tinygltf 2.7.0 and OpenImageIO 2.4.7, each closed by the loader
// and proven here with files the test writes. Traversal is checked by the files actually
// opened: the loader's own open hook, and inotify on the folder around the model.
#include "tinygltf_bridge.hpp"

#include <ink/assets/gltf_loader.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

using namespace ink;
using namespace ink::assets;
using namespace ink::assets::fixtures;

// Reports every file opened inside one folder, by anyone (inotify IN_OPEN).
class OpenWatch {
  public:
    explicit OpenWatch(const fs::path& folder) {
        m_fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
        EXPECT_GE(m_fd, 0);
        EXPECT_GE(inotify_add_watch(m_fd, folder.c_str(), IN_OPEN | IN_ACCESS), 0);
    }
    ~OpenWatch() { close(m_fd); }
    OpenWatch(const OpenWatch&) = delete;
    OpenWatch& operator=(const OpenWatch&) = delete;

    /// Names opened since the last call.
    std::vector<std::string> opened() {
        std::vector<std::string> names;
        alignas(inotify_event) char buffer[16384];
        for (;;) {
            const ssize_t n = read(m_fd, buffer, sizeof buffer);
            if (n <= 0) {
                break;
            }
            for (ssize_t at = 0; at < n;) {
                const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
                names.emplace_back(event->len > 0 ? event->name : "");
                at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
            }
        }
        return names;
    }

  private:
    int m_fd = -1;
};

// Changes the working directory for a scope (tinygltf's default callbacks fall back to it).
class ScopedCwd {
  public:
    explicit ScopedCwd(const fs::path& to) : m_old(fs::current_path()) { fs::current_path(to); }
    ~ScopedCwd() { fs::current_path(m_old); }
    ScopedCwd(const ScopedCwd&) = delete;
    ScopedCwd& operator=(const ScopedCwd&) = delete;

  private:
    fs::path m_old;
};

// outside/secret.bin next to outside/model/, the folder the model lives in.
class Traversal : public ::testing::Test {
  protected:
    void SetUp() override {
        outside = tmp.path() / "outside";
        model_dir = outside / "model";
        fs::create_directories(model_dir);
        // A planted file the right size for the triangle's buffer, so only the guard stops it.
        triangle_writer();
        write_file(outside / "secret.bin", triangle.bin);
        write_file(outside / "secret.png", make_png(2, 2));
    }

    void triangle_writer() {
        const int pos = triangle.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
        triangle.node({{"mesh", triangle.mesh({{"attributes", {{"POSITION", pos}}}})}});
        triangle.scene({0});
    }

    // Writes the triangle with `uri` as its buffer and loads it, recording what was opened.
    Result<Model> load_with_buffer_uri(const std::string& uri) {
        nlohmann::json doc = triangle.doc;
        doc["buffers"] =
            nlohmann::json::array({{{"byteLength", triangle.bin.size()}, {"uri", uri}}});
        const fs::path file = model_dir / "scene.gltf";
        write_text(file, doc.dump());
        return load_recorded(file);
    }

    Result<Model> load_recorded(const fs::path& file) {
        LoadOptions options;
        options.on_open = [this](const fs::path& p) { opened.push_back(p); };
        return load_gltf(file, options);
    }

    // Everything the loader opened lies inside the model's folder, and nobody opened the
    // planted files next to it.
    void expect_nothing_outside_opened(OpenWatch& watch) {
        const std::string inside = fs::canonical(model_dir).string() + "/";
        for (const fs::path& p : opened) {
            EXPECT_TRUE(p.string().starts_with(inside)) << "opened " << p;
        }
        for (const std::string& name : watch.opened()) {
            EXPECT_NE(name, "secret.bin");
            EXPECT_NE(name, "secret.png");
        }
    }

    TempDir tmp;
    fs::path outside;
    fs::path model_dir;
    GltfWriter triangle;
    std::vector<fs::path> opened;
};

TEST_F(Traversal, UrisLeavingTheFolderAreRefusedBeforeOpening) {
    const std::string secret = (outside / "secret.bin").string();
    const std::vector<std::string> uris = {
        "../secret.bin",        "%2e%2e/secret.bin",      "%2E%2E%2Fsecret.bin",
        "sub/../../secret.bin", "./../secret.bin",        secret,
        "//" + secret,          "file://" + secret,       "file:" + secret,
        "FILE:../secret.bin",   "%2F" + secret.substr(1), "http://example.com/secret.bin",
        "C:/secret.bin",
    };
    OpenWatch watch(outside);
    for (const std::string& uri : uris) {
        opened.clear();
        Result<Model> model = load_with_buffer_uri(uri);
        ASSERT_FALSE(model) << uri;
        EXPECT_EQ(model.error().kind, ErrorKind::InvalidInput) << uri;
        EXPECT_EQ(model.error().exit_code(), 2);
        EXPECT_NE(model.error().message.find("/buffers/0/uri"), std::string::npos)
            << model.error().message;
        EXPECT_NE(model.error().message.find(uri), std::string::npos) << model.error().message;
        expect_nothing_outside_opened(watch);
    }
}

TEST_F(Traversal, TinygltfCallbacksAloneRefuseTraversal) {
    // The same URIs straight into the tinygltf bridge, without the loader's pre-checks: the
    // file-system callbacks are the last line and must hold on their own.
    fs::create_symlink("../secret.bin", model_dir / "link.bin");
    auto jail = detail::FolderJail::create(model_dir);
    ASSERT_TRUE(jail);
    LoadOptions options;
    options.on_open = [this](const fs::path& p) { opened.push_back(p); };
    OpenWatch watch(outside);
    const std::string secret = (outside / "secret.bin").string();
    for (const std::string& uri :
         {std::string("../secret.bin"), std::string("%2e%2e/secret.bin"), secret,
          "file://" + secret, std::string("link.bin"), std::string("sub/../../secret.bin")}) {
        nlohmann::json doc = triangle.doc;
        doc["buffers"] =
            nlohmann::json::array({{{"byteLength", triangle.bin.size()}, {"uri", uri}}});
        detail::Diagnostics diag("scene.gltf");
        const std::string text = doc.dump();
        EXPECT_FALSE(detail::parse_gltf_json(text, *jail, options, diag)) << uri;
        expect_nothing_outside_opened(watch);
    }
}

TEST_F(Traversal, SymlinksDirectoriesFifosAndNulAreRefused) {
    fs::create_symlink("../secret.bin", model_dir / "link.bin");
    fs::create_directory_symlink("..", model_dir / "up");
    fs::create_symlink("/dev/zero", model_dir / "zero.bin");
    fs::create_directory(model_dir / "folder.bin");
    ASSERT_EQ(mkfifo((model_dir / "fifo.bin").c_str(), 0600), 0) << std::strerror(errno);
    const std::vector<std::string> uris = {"link.bin", "up/secret.bin", "zero.bin", "folder.bin",
                                           "fifo.bin", "%00secret.bin", "a%00.bin", "."};
    OpenWatch watch(outside);
    for (const std::string& uri : uris) {
        opened.clear();
        Result<Model> model = load_with_buffer_uri(uri); // a FIFO opened for reading would hang
        ASSERT_FALSE(model) << uri;
        EXPECT_EQ(model.error().exit_code(), 2) << uri;
        EXPECT_NE(model.error().message.find(uri), std::string::npos) << model.error().message;
        expect_nothing_outside_opened(watch);
    }
}

TEST_F(Traversal, CurrentDirectoryIsNeverSearched) {
    // tinygltf's FindFile tries "./<uri>" after the model's folder.
    const fs::path cwd = tmp.path() / "cwd";
    write_file(cwd / "only_here.bin", triangle.bin);
    OpenWatch watch(cwd);
    ScopedCwd in(cwd);
    Result<Model> model = load_with_buffer_uri("only_here.bin");
    ASSERT_FALSE(model);
    EXPECT_NE(model.error().message.find("\"only_here.bin\": file not found"), std::string::npos)
        << model.error().message;
    for (const std::string& name : watch.opened()) {
        EXPECT_NE(name, "only_here.bin");
    }
}

TEST_F(Traversal, ShellSyntaxIsNeverExpanded) {
    const fs::path cwd = tmp.path() / "cwd";
    fs::create_directories(cwd);
    ScopedCwd in(cwd);
    const std::vector<std::string> uris = {
        "$(touch PWNED).bin", "`touch PWNED`.bin", "x;touch PWNED;.bin",   "|touch PWNED",
        "$HOME/secret.bin",   "~/secret.bin",      "${PWD}/../secret.bin", "*.bin"};
    OpenWatch watch(outside);
    for (const std::string& uri : uris) {
        opened.clear();
        Result<Model> model = load_with_buffer_uri(uri);
        ASSERT_FALSE(model) << uri;
        EXPECT_EQ(model.error().exit_code(), 2);
        EXPECT_NE(model.error().message.find("\"" + uri + "\""), std::string::npos)
            << model.error().message;
        expect_nothing_outside_opened(watch);
    }
    for (const fs::path& where : {cwd, model_dir, outside, fs::path("/tmp")}) {
        EXPECT_FALSE(fs::exists(where / "PWNED")) << where;
    }
}

TEST_F(Traversal, ImageUrisLeavingTheFolderAreRefused) {
    GltfWriter w = triangle;
    w.doc["images"] = nlohmann::json::array({{{"uri", "../secret.png"}}});
    w.doc["textures"] = nlohmann::json::array({{{"source", 0}}});
    OpenWatch watch(outside);
    Result<Model> model = load_recorded(w.write_gltf(model_dir, "img"));
    ASSERT_FALSE(model);
    EXPECT_NE(model.error().message.find("/images/0/uri"), std::string::npos)
        << model.error().message;
    expect_nothing_outside_opened(watch);
}

TEST_F(Traversal, RelativeFilesInsideTheFolderStillLoad) {
    for (const std::string uri : {"data.bin", "sub/data.bin", "sub/../data.bin", "my%20data.bin"}) {
        const std::string name = uri == "my%20data.bin" ? "my data.bin" : uri;
        write_file(fs::weakly_canonical(model_dir / name), triangle.bin);
        opened.clear();
        Result<Model> model = load_with_buffer_uri(uri);
        ASSERT_TRUE(model) << uri << ": " << model.error().message;
        EXPECT_EQ(model->triangle_count, 1u);
        EXPECT_EQ(opened.size(), 2u) << "the .gltf and its buffer, nothing else";
    }
}

} // namespace
