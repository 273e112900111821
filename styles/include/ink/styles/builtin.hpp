#pragma once
// Registers Inkwell's built-in styles (plain, cel-rgb, cel-hsl, cel-bands, ...).

#include <ink/render/style_library.hpp>

namespace ink::styles {

/// Adds every built-in style to the library.
void register_builtin_styles(render::StyleLibrary& library);

} // namespace ink::styles
