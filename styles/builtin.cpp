#include "cel/cel_style.hpp"
#include "plain/plain_style.hpp"

#include <ink/styles/builtin.hpp>

namespace ink::styles {

void register_builtin_styles(render::StyleLibrary& library) {
    library.add(scene::ShadingModel::Plain, std::make_unique<PlainStyle>());
    library.add(scene::ShadingModel::CelRgb, std::make_unique<CelStyle>(CelMode::Rgb));
    library.add(scene::ShadingModel::CelHsl, std::make_unique<CelStyle>(CelMode::Hsl));
    library.add(scene::ShadingModel::CelBands, std::make_unique<CelStyle>(CelMode::Bands));
}

} // namespace ink::styles
