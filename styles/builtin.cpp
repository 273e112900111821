#include <ink/styles/builtin.hpp>

#include "plain/plain_style.hpp"

namespace ink::styles {

void register_builtin_styles(render::StyleLibrary& library) {
    library.add(scene::ShadingModel::Plain, std::make_unique<PlainStyle>());
}

} // namespace ink::styles
