#include "cel/cel_style.hpp"
#include "hatch/hatch_style.hpp"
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
    add_hatch_styles(programs); // hatch and combined, sharing one TAM set
    for (auto& program : programs) {
        auto id = library.add(std::move(program));
        if (!id) {
            return id.error();
        }
    }
    return {};
}

Result<std::uint16_t> add_tam(const render::StyleLibrary& library, std::string_view name_or_dir) {
    const auto id = library.id_named("hatch");
    const auto* hatch = id ? dynamic_cast<const HatchStyle*>(library.find(*id)) : nullptr;
    if (hatch == nullptr) {
        return error(ErrorKind::InvalidInput, "add_tam: the hatch style is not registered");
    }
    return hatch->tams().add(name_or_dir);
}

} // namespace ink::styles
