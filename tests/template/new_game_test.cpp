// scripts/new-game as a user runs it: bad names and occupied folders are refused with one line
// and exit code 2, touching nothing; a good call writes a complete project.
#include <ink/test/tool_process.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path NEW_GAME = fs::path(INK_SOURCE_DIR) / "scripts" / "new-game";

ink::test::ToolResult new_game(const std::string& args) {
    return ink::test::run_tool(NEW_GAME, args);
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t lines(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// A fresh folder for one test, removed at the end.
struct TempDir {
    fs::path path = ink::test::unique_temp("new-game");
    TempDir() { fs::create_directories(path); }
    ~TempDir() { fs::remove_all(path); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

TEST(NewGame, RefusesANameThatIsNotAnIdentifierWithOneLineAndExitCode2) {
    TempDir tmp;
    const fs::path dir = tmp.path / "game";
    for (const std::string name :
         {"1game", "my-game", "'my game'", "game.x", "'na\xc3\xafve'", "''", "test", "all"}) {
        const ink::test::ToolResult r = new_game(name + " " + dir.string());
        EXPECT_EQ(r.code, 2) << name << ": " << r.all();
        EXPECT_EQ(lines(r.err), 1u) << name << ": " << r.err;
        EXPECT_EQ(r.err.rfind("new-game: NAME", 0), 0u) << name << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << name << ": " << r.out;
        EXPECT_FALSE(fs::exists(dir)) << name << ": nothing is created";
    }
}

TEST(NewGame, RefusesANonEmptyFolderAndLeavesEverythingInItAsItWas) {
    TempDir tmp;
    const fs::path dir = tmp.path / "occupied";
    fs::create_directories(dir / "src");
    std::ofstream(dir / "CMakeLists.txt") << "project(mine)\n";
    std::ofstream(dir / "src" / "main.cpp") << "int main() {}\n";
    const auto before = fs::last_write_time(dir / "CMakeLists.txt");

    const ink::test::ToolResult r = new_game("mygame " + dir.string());
    EXPECT_EQ(r.code, 2) << r.all();
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find("not empty"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(dir.string()), std::string::npos) << "names the folder: " << r.err;

    std::vector<std::string> entries;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
        entries.push_back(fs::relative(e.path(), dir).string());
    }
    std::sort(entries.begin(), entries.end());
    EXPECT_EQ(entries, (std::vector<std::string>{"CMakeLists.txt", "src", "src/main.cpp"}));
    EXPECT_EQ(read_file(dir / "CMakeLists.txt"), "project(mine)\n");
    EXPECT_EQ(read_file(dir / "src" / "main.cpp"), "int main() {}\n");
    EXPECT_EQ(fs::last_write_time(dir / "CMakeLists.txt"), before);

    // A lone hidden file makes a folder non-empty too; a file is no folder.
    const fs::path hidden = tmp.path / "hidden";
    fs::create_directories(hidden);
    std::ofstream(hidden / ".git") << "gitdir: elsewhere\n";
    EXPECT_EQ(new_game("mygame " + hidden.string()).code, 2);
    EXPECT_EQ(read_file(hidden / ".git"), "gitdir: elsewhere\n");
    const ink::test::ToolResult file = new_game("mygame " + (dir / "CMakeLists.txt").string());
    EXPECT_EQ(file.code, 2) << file.all();
    EXPECT_NE(file.err.find("not a folder"), std::string::npos) << file.err;
}

TEST(NewGame, BadArgumentsExit2AndHelpExits0) {
    for (const std::string args : {"", "onlyname", "a b c", "--frobnicate a b", "a b --inkwell"}) {
        const ink::test::ToolResult r = new_game(args);
        EXPECT_EQ(r.code, 2) << "'" << args << "': " << r.all();
        EXPECT_EQ(lines(r.err), 1u) << "'" << args << "': " << r.err;
    }
    const ink::test::ToolResult help = new_game("--help");
    EXPECT_EQ(help.code, 0) << help.all();
    EXPECT_EQ(help.out.rfind("Usage: scripts/new-game NAME DIR", 0), 0u) << help.out;
    EXPECT_TRUE(help.err.empty()) << help.err;
}

TEST(NewGame, FillsAnEmptyFolderWithACompleteProjectNamedAfterTheGame) {
    TempDir tmp; // exists and is empty: accepted
    const ink::test::ToolResult r = new_game("inkjet " + tmp.path.string() + " --inkwell /opt/ink");
    ASSERT_EQ(r.code, 0) << r.all();
    EXPECT_TRUE(r.err.empty()) << r.err;
    for (const char* file :
         {"CMakeLists.txt", "CMakePresets.json", "README.md", ".gitignore", "src/main.cpp",
          "src/game.hpp", "src/game.cpp", "tests/game_test.cpp", "assets/scene.gltf"}) {
        EXPECT_TRUE(fs::is_regular_file(tmp.path / file)) << file;
    }
    EXPECT_FALSE(fs::exists(tmp.path / "gitignore"));
    for (const auto& e : fs::recursive_directory_iterator(tmp.path)) {
        if (e.is_regular_file()) {
            EXPECT_EQ(read_file(e.path()).find('@' + std::string("NAME@")), std::string::npos)
                << e.path() << " still holds a placeholder";
        }
    }
    const std::string cmake = read_file(tmp.path / "CMakeLists.txt");
    EXPECT_NE(cmake.find("project(inkjet "), std::string::npos) << cmake;
    EXPECT_NE(cmake.find("find_package(Inkwell"), std::string::npos);
    EXPECT_NE(cmake.find("Inkwell::Inkwell"), std::string::npos);
    const std::string readme = read_file(tmp.path / "README.md");
    EXPECT_EQ(readme.rfind("# inkjet\n", 0), 0u) << readme;
    EXPECT_NE(readme.find("cmake --preset release -DCMAKE_PREFIX_PATH=/opt/ink\n"),
              std::string::npos)
        << readme;
    EXPECT_NE(readme.find("build/bin/inkjet"), std::string::npos);
    EXPECT_EQ(read_file(tmp.path / "src" / "main.cpp"),
              read_file(fs::path(INK_SOURCE_DIR) / "template" / "src" / "main.cpp"))
        << "code is copied as it is";
}

} // namespace
