// Every file of the corpora present on this machine, each loaded in a forked child with a
// 10 s deadline and its peak memory measured: it loads, or it is refused with an error naming
// the file; it never crashes, hangs or passes 1 GiB. For the Khronos glTF-Validator files the
// issue's acceptance rules are checked at the loader API (inkwell-render maps a refusal to
// exit code 2 through Error::exit_code()).
#include <ink/assets/gltf_loader.hpp>
#include <ink/core/log.hpp>
#include <ink/test/gltf_corpus.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <poll.h>
#include <signal.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

using namespace ink;
namespace fs = std::filesystem;
using nlohmann::json;
using test::corpus_dir;
using test::gltf_files;
using test::must_be_refused;
using test::must_load;
using test::read_file;

constexpr double DEADLINE_SECONDS = 10.0;
constexpr long MEMORY_LIMIT_KB = 1024L * 1024L; // 1 GiB

struct Outcome {
    enum class Kind { Loaded, Refused, Crashed, TimedOut } kind = Kind::Crashed;
    int exit_code = 0;   ///< Error::exit_code() of a refusal
    std::string message; ///< the error, or a summary of what loaded
    bool non_finite = false;
    std::size_t triangles = 0;
    double seconds = 0.0;
    long max_rss_kb = 0;
    int signal = 0;
};

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Runs in the child: load, then report one line on the pipe.
[[noreturn]] void child(const fs::path& file, int out) {
#if !defined(__SANITIZE_ADDRESS__)
    // A hard stop well above the 1 GiB the test allows, so a bomb cannot take the machine.
    const rlimit address_space{3ull << 30, 3ull << 30};
    setrlimit(RLIMIT_AS, &address_space);
#endif
    const rlimit cpu{30, 30};
    setrlimit(RLIMIT_CPU, &cpu);
    log::set_level(log::Level::Off);
    Result<assets::Model> model = assets::load_gltf(file);
    std::string line;
    if (model) {
        bool bad = false;
        for (const scene::MeshData& mesh : model->meshes) {
            for (const scene::Vertex& v : mesh.vertices) {
                bad = bad || !finite(v.position) || !finite(v.normal) ||
                      !finite(v.outline_normal) || !std::isfinite(v.uv.x) || !std::isfinite(v.uv.y);
            }
        }
        line = "L " + std::to_string(bad ? 1 : 0) + " " + std::to_string(model->triangle_count) +
               " meshes=" + std::to_string(model->meshes.size()) +
               " warnings=" + std::to_string(model->warnings.size());
    } else {
        line = "R " + std::to_string(model.error().exit_code()) + " " + model.error().message;
    }
    std::size_t done = 0;
    while (done < line.size()) {
        const ssize_t n = write(out, line.data() + done, line.size() - done);
        if (n <= 0) {
            break;
        }
        done += static_cast<std::size_t>(n);
    }
    _exit(0);
}

Outcome load_isolated(const fs::path& file) {
    Outcome outcome;
    int fds[2];
    if (pipe2(fds, O_CLOEXEC) != 0) {
        outcome.message = "pipe failed";
        return outcome;
    }
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        child(file, fds[1]);
    }
    close(fds[1]);
    std::string text;
    bool timed_out = false;
    for (;;) {
        const double left =
            DEADLINE_SECONDS -
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (left <= 0.0) {
            timed_out = true;
            break;
        }
        pollfd p{fds[0], POLLIN, 0};
        if (poll(&p, 1, static_cast<int>(left * 1000.0) + 1) <= 0) {
            continue;
        }
        char buffer[4096];
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n <= 0) {
            break; // EOF: the child is gone
        }
        text.append(buffer, static_cast<std::size_t>(n));
    }
    close(fds[0]);
    if (timed_out) {
        kill(pid, SIGKILL);
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    outcome.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    outcome.max_rss_kb = usage.ru_maxrss;
    if (timed_out) {
        outcome.kind = Outcome::Kind::TimedOut;
    } else if (WIFSIGNALED(status) || !WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
               text.size() < 2) {
        outcome.kind = Outcome::Kind::Crashed;
        outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    } else if (text[0] == 'L') {
        outcome.kind = Outcome::Kind::Loaded;
        outcome.non_finite = text[2] == '1';
        outcome.triangles = std::strtoull(text.c_str() + 4, nullptr, 10);
        outcome.message = text.substr(2);
    } else {
        outcome.kind = Outcome::Kind::Refused;
        outcome.exit_code = std::atoi(text.c_str() + 2);
        outcome.message = text.substr(4);
    }
    return outcome;
}

// The universal rules: no crash, no hang, no memory blow-up; a refusal names the file.
std::vector<std::string> check_universal(const fs::path& file, const Outcome& o) {
    std::vector<std::string> problems;
    const std::string name = file.string();
    switch (o.kind) {
    case Outcome::Kind::Crashed:
        problems.push_back(name + ": crashed (signal " + std::to_string(o.signal) + ")");
        break;
    case Outcome::Kind::TimedOut:
        problems.push_back(name + ": still running after 10 s");
        break;
    case Outcome::Kind::Refused:
        if (!o.message.starts_with(name + ": ") || o.message.size() <= name.size() + 2) {
            problems.push_back(name + ": refusal does not name the file: " + o.message);
        }
        if (o.exit_code != 2) {
            problems.push_back(name + ": refused with exit code " + std::to_string(o.exit_code));
        }
        break;
    case Outcome::Kind::Loaded:
        if (o.non_finite) {
            problems.push_back(name + ": loaded NaN or infinite vertex data");
        }
        break;
    }
    if (o.max_rss_kb > MEMORY_LIMIT_KB) {
        problems.push_back(name + ": peak memory " + std::to_string(o.max_rss_kb / 1024) + " MiB");
    }
    return problems;
}

void print_summary(const std::string& what, std::size_t files, std::size_t loaded,
                   std::size_t refused) {
    std::printf("%s: %zu files, %zu loaded, %zu refused\n", what.c_str(), files, loaded, refused);
}

TEST(Corpus, GltfValidatorAcceptanceRules) {
    const fs::path root = corpus_dir() / "gltf-validator" / "test";
    if (!fs::is_directory(root)) {
        GTEST_SKIP() << "no glTF-Validator corpus at " << root;
    }
    std::vector<std::string> problems;
    std::size_t files = 0, loaded = 0, refused = 0, invalid = 0, invalid_refused = 0;
    std::size_t must_reject_count = 0, must_load_count = 0;
    for (const fs::path& asset : gltf_files(root)) {
        const fs::path report_path = asset.string() + ".report.json";
        const json report = json::parse(read_file(report_path), nullptr, false);
        if (!report.is_object()) {
            continue;
        }
        ++files;
        const Outcome o = load_isolated(asset);
        auto universal = check_universal(asset, o);
        problems.insert(problems.end(), universal.begin(), universal.end());
        loaded += o.kind == Outcome::Kind::Loaded;
        refused += o.kind == Outcome::Kind::Refused;

        const int errors = report["issues"].value("numErrors", 0);
        bool rejectable = false;
        std::string codes;
        for (const json& m : report["issues"].value("messages", json::array())) {
            if (m.value("severity", -1) == 0) {
                const std::string code = m.value("code", "");
                codes += code + " ";
                rejectable = rejectable || must_be_refused(code);
            }
        }
        if (errors > 0) {
            ++invalid;
            invalid_refused += o.kind == Outcome::Kind::Refused;
        }
        if (rejectable) {
            ++must_reject_count;
            if (o.kind != Outcome::Kind::Refused || o.exit_code != 2) {
                problems.push_back(asset.string() + ": has " + codes + "but was not refused");
            }
        } else if (errors == 0 && must_load(asset)) {
            ++must_load_count;
            if (o.kind != Outcome::Kind::Loaded) {
                problems.push_back(asset.string() + ": valid but refused: " + o.message);
            }
        }
    }
    print_summary("glTF-Validator", files, loaded, refused);
    std::printf("  %zu must be refused, %zu must load; %zu of %zu invalid assets refused\n",
                must_reject_count, must_load_count, invalid_refused, invalid);
    EXPECT_GT(must_reject_count, 30u);
    EXPECT_GT(must_load_count, 90u);
    for (const std::string& p : problems) {
        ADD_FAILURE() << p;
    }
}

// The corpora with no expected results: every file loads or is refused cleanly.
void check_folder(const fs::path& root, const std::string& what, bool all_must_load) {
    if (!fs::is_directory(root)) {
        GTEST_SKIP() << "no " << what << " at " << root;
    }
    std::size_t files = 0, loaded = 0, refused = 0;
    for (const fs::path& file : gltf_files(root)) {
        ++files;
        const Outcome o = load_isolated(file);
        for (const std::string& p : check_universal(file, o)) {
            ADD_FAILURE() << p;
        }
        loaded += o.kind == Outcome::Kind::Loaded;
        refused += o.kind == Outcome::Kind::Refused;
        std::printf("  %-8s %6.2fs %5ld MiB  %s  %s\n",
                    o.kind == Outcome::Kind::Loaded ? "loaded" : "refused", o.seconds,
                    o.max_rss_kb / 1024, fs::relative(file, root).c_str(),
                    o.kind == Outcome::Kind::Loaded
                        ? o.message.c_str()
                        : o.message.substr(file.string().size()).c_str());
        if (all_must_load) {
            EXPECT_EQ(o.kind, Outcome::Kind::Loaded) << file << ": " << o.message;
            EXPECT_GT(o.triangles, 0u) << file;
        }
    }
    print_summary(what, files, loaded, refused);
    EXPECT_GT(files, 0u);
}

TEST(Corpus, TinygltfRegressionFiles) {
    check_folder(corpus_dir() / "tinygltf", "tinygltf corpus", false);
}

TEST(Corpus, RealModelsLoad) {
    check_folder(corpus_dir() / "models", "real models", true);
}

TEST(Corpus, RealWorldNaNScene) {
    const fs::path file = corpus_dir() / "real-world" / "subpass_scene_opaque.gltf";
    if (!fs::is_regular_file(file)) {
        GTEST_SKIP() << "no " << file;
    }
    const Outcome o = load_isolated(file);
    for (const std::string& p : check_universal(file, o)) {
        ADD_FAILURE() << p;
    }
    // Refused, or loaded with the bad data repaired or dropped: never NaN in what is drawn.
    EXPECT_TRUE(o.kind == Outcome::Kind::Refused ||
                (o.kind == Outcome::Kind::Loaded && !o.non_finite));
    check_folder(corpus_dir() / "real-world", "real-world corpus", false);
}

TEST(Corpus, TinygltfIssue416Survives) {
    const fs::path file = corpus_dir() / "tinygltf" / "tests" / "issue-416.gltf";
    if (!fs::is_regular_file(file)) {
        GTEST_SKIP() << "no " << file;
    }
    const Outcome o = load_isolated(file); // tinygltf alone throws std::bad_alloc here
    for (const std::string& p : check_universal(file, o)) {
        ADD_FAILURE() << p;
    }
    EXPECT_NE(o.kind, Outcome::Kind::Crashed);
}

TEST(Corpus, AssimpGltf2Models) {
    check_folder("/usr/share/assimp/models/glTF2", "assimp glTF2 models", false);
}

} // namespace
