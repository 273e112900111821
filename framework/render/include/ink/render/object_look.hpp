#pragma once
// An object's look as files write it: a style with its parameters and an outline. Level objects
// (docs/levels.md) and glTF nodes' `extras.inkwell` (docs/assets.md) both go through here, and
// through StyleLibrary::parse for the style: one parser, one set of rules and messages.

#include <ink/core/json_reader.hpp>
#include <ink/render/style_library.hpp>
#include <ink/scene/components.hpp>

#include <optional>

namespace ink::render {

/// What an object's JSON says about its look.
struct ObjectLook {
    std::optional<StyleValue> style;       ///< set when the object names a style or parameter
    std::optional<scene::Outline> outline; ///< set when the object has an "outline" key
};

/// Reads the "style" key with the style's parameters and the "outline" key. The style is read
/// when `always_style` or when any key other than "outline" is present (then `fallback` is the
/// style when "style" is absent). Unread keys are left for the caller to warn about.
Result<ObjectLook> parse_look(const StyleLibrary& styles, JsonReader& in, bool always_style,
                              scene::StyleId fallback = scene::DEFAULT_STYLE);

/// Reads an outline: false / "none" (off), true / "hull" / "edges" / "both" (on, with that
/// method), or {"enabled", "method", "width", "unit": "pixels"|"world", "color": [r, g, b]}
/// over `out`'s values. Unknown keys in the object warn.
Result<void> parse_outline(JsonReader& in, std::string_view key, scene::Outline& out);

/// Gives the entity the look's Style (with its parameter components) and Outline.
void apply_look(const ObjectLook& look, ecs::World& world, ecs::Entity e);

} // namespace ink::render
