#pragma once
// The command-line contract shared by Inkwell's tools: --help prints the help and exits 0; a bad
// argument prints one line on stderr and exits 2; internal failures exit 1.

#include <ink/core/result.hpp>

#include <CLI/CLI.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace ink::tools {

/// Parses argv; returns an exit code when the program should stop now (help or bad argument).
std::optional<int> parse_cli(CLI::App& app, int argc, char** argv);

/// Prints "<tool>: <message>" on stderr and returns `code` (for `return fail(...)`).
int fail(std::string_view tool, std::string_view message, int code = 2);

/// The values a numeric flag accepts: always finite (never NaN or an infinity).
struct NumberRange {
    double min = std::numeric_limits<double>::lowest();
    double max = std::numeric_limits<double>::max(); ///< max(): no upper bound
    bool integer = false;       ///< whole numbers only (written without a fraction or exponent)
    bool min_exclusive = false; ///< min itself is refused (e.g. "> 0")

    /// The range as people write it: "a whole number from 1 to 16384", "a number > 0".
    [[nodiscard]] std::string describe() const;
    /// The same as an interval, for --help: "in [1, 16384]", "in (0, 1e+12]".
    [[nodiscard]] std::string interval() const;
};

/// Reads a flag's value: a finite number within `range`. The error is "must be <range>, got
/// '<text>'" (one line, for "<tool>: <flag>: <error>").
Result<double> parse_number(std::string_view text, const NumberRange& range);

/// A CLI11 check of a numeric option through parse_number(); --help shows the range.
CLI::Validator number_in(const NumberRange& range);

/// Adds --width and --height ("<what> width in pixels", 1..16384, defaults shown).
void add_size_options(CLI::App& app, std::uint32_t& width, std::uint32_t& height,
                      const std::string& what);

/// Adds --device: cpu (lavapipe), gpu, or part of a device name.
void add_device_option(CLI::App& app, std::string& device);

/// Adds --validate: the Vulkan validation layer on, any message fails the run.
void add_validate_flag(CLI::App& app, bool& validate);

} // namespace ink::tools
