#pragma once
// Inkwell's built-in styles as a plugin: `app.add_plugin(ink::styles::BuiltinStyles{})` adds
// plain (the default style: registered first), cel-rgb, cel-hsl, cel-bands, hatch and
// combined, and the outline passes (OutlinePlugin). A new built-in style adds its registration
// line to add_builtin_styles().

#include <ink/core/check.hpp>
#include <ink/render/style_library.hpp>
#include <ink/styles/outline.hpp>

#include <cstdint>
#include <string_view>

namespace ink::styles {

/// Adds every built-in style to the library (plain first, so it is the default style).
Result<void> add_builtin_styles(render::StyleLibrary& library);

/// Registers a Tonal Art Map (a built-in name: hatch, crosshatch, stipple, splotch; or a TAM
/// folder) with the library's hatching styles; returns the index HatchParams::tam takes. It
/// reaches the GPU at the next App::prepare(). An error when hatch is not registered.
Result<std::uint16_t> add_tam(const render::StyleLibrary& library, std::string_view name_or_dir);

/// The plugin: `app.add_plugin(styles::BuiltinStyles{})`.
struct BuiltinStyles {
    template <class App>
    void build(App& app) {
        const Result<void> added = add_builtin_styles(app.styles());
        INK_CHECK(added.ok(), "built-in styles registered twice");
        app.add_plugin(OutlinePlugin{});
    }
};

} // namespace ink::styles
