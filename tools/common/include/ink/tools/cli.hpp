#pragma once
// The command-line contract shared by Inkwell's tools: --help prints the help and exits 0; a bad
// argument prints one line on stderr and exits 2; internal failures exit 1.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace ink::tools {

/// Parses argv; returns an exit code when the program should stop now (help or bad argument).
std::optional<int> parse_cli(CLI::App& app, int argc, char** argv);

/// Prints "<tool>: <message>" on stderr and returns `code` (for `return fail(...)`).
int fail(std::string_view tool, std::string_view message, int code = 2);

/// Adds --width and --height ("<what> width in pixels", 1..16384, defaults shown).
void add_size_options(CLI::App& app, std::uint32_t& width, std::uint32_t& height,
                      const std::string& what);

/// Adds --device: cpu (lavapipe), gpu, or part of a device name.
void add_device_option(CLI::App& app, std::string& device);

/// Adds --validate: the Vulkan validation layer on, any message fails the run.
void add_validate_flag(CLI::App& app, bool& validate);

} // namespace ink::tools
