#include <ink/tools/cli.hpp>

#include <cstdio>
#include <iostream>
#include <string>

namespace ink::tools {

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
    app.add_option("--width", width, what + " width in pixels")
        ->check(CLI::Range(1u, 16384u))
        ->capture_default_str();
    app.add_option("--height", height, what + " height in pixels")
        ->check(CLI::Range(1u, 16384u))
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
