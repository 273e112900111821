#include "cel/cel_style.hpp"
#include "plain/plain_style.hpp"

#include <ink/styles/builtin.hpp>

#include <memory>
#include <vector>

namespace ink::styles {

Result<void> add_builtin_styles(render::StyleLibrary& library) {
    std::vector<std::unique_ptr<render::StyleProgram>> programs;
    programs.push_back(std::make_unique<PlainStyle>()); // first: the default style
    programs.push_back(std::make_unique<CelStyle>(CelMode::Rgb));
    programs.push_back(std::make_unique<CelStyle>(CelMode::Hsl));
    programs.push_back(std::make_unique<CelStyle>(CelMode::Bands));
    for (auto& program : programs) {
        auto id = library.add(std::move(program));
        if (!id) {
            return id.error();
        }
    }
    return {};
}

} // namespace ink::styles
