#include <ink/tools/cli.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <system_error>

namespace ink::tools {
namespace {

// A bound as people write it: integers without a fraction, others in 6 significant digits.
std::string bound(double v, bool integer) {
    if (integer) {
        return std::to_string(static_cast<long long>(v));
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

} // namespace

std::string NumberRange::describe() const {
    const std::string what = integer ? "a whole number" : "a number";
    const bool low = min != std::numeric_limits<double>::lowest();
    const bool high = max != std::numeric_limits<double>::max();
    if (low && high && !min_exclusive) {
        return what + " from " + bound(min, integer) + " to " + bound(max, integer);
    }
    std::string out = what;
    if (low) {
        out += (min_exclusive ? " > " : " >= ") + bound(min, integer);
    }
    if (high) {
        out += (low ? " and <= " : " <= ") + bound(max, integer);
    }
    return out;
}

std::string NumberRange::interval() const {
    const bool low = min != std::numeric_limits<double>::lowest();
    const bool high = max != std::numeric_limits<double>::max();
    return std::string("in ") + (low && !min_exclusive ? "[" : "(") +
           (low ? bound(min, integer) : "-inf") + ", " + (high ? bound(max, integer) : "inf") +
           (high ? "]" : ")");
}

Result<double> parse_number(std::string_view text, const NumberRange& range) {
    double value = 0.0;
    bool read = false;
    const char* end = text.data() + text.size();
    if (range.integer) {
        long long n = 0;
        const auto [ptr, ec] = std::from_chars(text.data(), end, n);
        read = ec == std::errc{} && ptr == end && !text.empty();
        value = static_cast<double>(n);
    } else {
        // from_chars reads "nan" and "inf" too; they are refused below with the range.
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        read = ec == std::errc{} && ptr == end && !text.empty();
    }
    const bool inside = read && std::isfinite(value) &&
                        (range.min_exclusive ? value > range.min : value >= range.min) &&
                        value <= range.max;
    if (!inside) {
        return error(ErrorKind::InvalidInput,
                     "must be " + range.describe() + ", got '" + std::string(text) + "'");
    }
    return value;
}

CLI::Validator number_in(const NumberRange& range) {
    return CLI::Validator(
        [range](std::string& text) -> std::string {
            auto v = parse_number(text, range);
            return v ? std::string() : v.error().message;
        },
        range.interval());
}

std::optional<int> parse_cli(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << app.help();
        return 0;
    } catch (const CLI::ParseError& e) {
        std::string message = e.what();
        if (auto nl = message.find('\n'); nl != std::string::npos) {
            message.resize(nl);
        }
        std::cerr << app.get_name() << ": " << message << " (see --help)\n";
        return 2;
    }
    return std::nullopt;
}

int fail(std::string_view tool, std::string_view message, int code) {
    std::cerr << tool << ": " << message << "\n";
    return code;
}

void add_size_options(CLI::App& app, std::uint32_t& width, std::uint32_t& height,
                      const std::string& what) {
    const NumberRange pixels{1, 16384, true};
    app.add_option("--width", width, what + " width in pixels")
        ->check(number_in(pixels))
        ->capture_default_str();
    app.add_option("--height", height, what + " height in pixels")
        ->check(number_in(pixels))
        ->capture_default_str();
}

void add_device_option(CLI::App& app, std::string& device) {
    app.add_option("--device", device,
                   "Vulkan device: cpu (lavapipe), gpu, or part of its name (env INK_DEVICE)");
}

void add_validate_flag(CLI::App& app, bool& validate) {
    app.add_flag("--validate", validate,
                 "enable the Vulkan validation layer; any warning or error fails the run");
}

} // namespace ink::tools
