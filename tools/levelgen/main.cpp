// inkwell-levelgen: writes the sample game's level (assets/levels/courtyard.gltf and its .bin)
// from the code in courtyard.cpp, so the level can be regenerated, reviewed and validated.
#include "courtyard.hpp"

#include <ink/tools/cli.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

namespace {

constexpr const char* TOOL = "inkwell-levelgen";

} // namespace

int main(int argc, char** argv) {
    std::string out;
    CLI::App cli{"Writes the sample courtyard level as glTF 2.0: FILE.gltf and FILE.bin beside it "
                 "(docs/game.md).",
                 TOOL};
    cli.add_option("--out", out, "output .gltf (the .bin is written next to it)")->required();
    if (auto code = ink::tools::parse_cli(cli, argc, argv)) {
        return *code;
    }
    const std::filesystem::path path(out);
    if (path.extension() != ".gltf") {
        return ink::tools::fail(TOOL, "--out " + out + ": must end in .gltf");
    }
    const std::filesystem::path folder = path.parent_path().empty() ? "." : path.parent_path();
    if (!std::filesystem::is_directory(folder)) {
        return ink::tools::fail(TOOL,
                                "--out " + out + ": folder " + folder.string() + " does not exist");
    }
    if (auto written = ink::levelgen::build_courtyard().write(path); !written) {
        return ink::tools::fail(TOOL, written.error().message);
    }
    std::printf("%s\n", out.c_str());
    return 0;
}
