#pragma once
// The command-line contract shared by Inkwell's tools: --help prints the help and exits 0; a bad
// argument prints one line on stderr and exits 2; internal failures exit 1.

#include <CLI/CLI.hpp>

#include <optional>
#include <string_view>

namespace ink::tools {

/// Parses argv; returns an exit code when the program should stop now (help or bad argument).
std::optional<int> parse_cli(CLI::App& app, int argc, char** argv);

/// Prints "<tool>: <message>" on stderr and returns `code` (for `return fail(...)`).
int fail(std::string_view tool, std::string_view message, int code = 2);

} // namespace ink::tools
