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

} // namespace ink::tools
