#pragma once
// Inkwell's built-in styles as a plugin: `app.add_plugin(ink::styles::BuiltinStyles{})` adds
// plain (the default style: registered first), cel-rgb, cel-hsl and cel-bands. A new built-in
// style adds its registration line to add_builtin_styles().

#include <ink/core/check.hpp>
#include <ink/render/style_library.hpp>

namespace ink::styles {

/// Adds every built-in style to the library (plain first, so it is the default style).
Result<void> add_builtin_styles(render::StyleLibrary& library);

/// The plugin: `app.add_plugin(styles::BuiltinStyles{})`.
struct BuiltinStyles {
    template <class App>
    void build(App& app) {
        const Result<void> added = add_builtin_styles(app.styles());
        INK_CHECK(added.ok(), "built-in styles registered twice");
    }
};

} // namespace ink::styles
