#include <ink/render/object_look.hpp>

#include <array>
#include <string_view>

namespace ink::render {
namespace {

constexpr std::array<std::string_view, 3> METHODS = {"hull", "edges", "both"};
constexpr std::array<std::string_view, 2> UNITS = {"pixels", "world"};

} // namespace

Result<void> parse_outline(JsonReader& in, std::string_view key, scene::Outline& out) {
    const nlohmann::json* v = in.find(key);
    if (v == nullptr) {
        return {};
    }
    if (v->is_boolean()) {
        out.enabled = v->get<bool>();
        return {};
    }
    if (v->is_string()) {
        const std::string s = v->get<std::string>();
        if (s == "none") {
            out.enabled = false;
            return {};
        }
        for (std::size_t i = 0; i < METHODS.size(); ++i) {
            if (METHODS[i] == s) {
                out.enabled = true;
                out.method = static_cast<scene::OutlineMethod>(i);
                return {};
            }
        }
    }
    if (!v->is_object()) {
        return in.fail(key, "must be false, \"none\", \"hull\", \"edges\", \"both\" or an "
                            "object, got " +
                                quote_json(*v));
    }
    auto object = in.object(key);
    if (!object) {
        return object.error();
    }
    JsonReader& o = **object;
    out.enabled = true;
    INK_TRY(o.read("enabled", out.enabled));
    std::string method;
    auto named = o.read("method", method);
    if (!named) {
        return named.error();
    }
    if (*named) {
        bool found = method == "none";
        if (found) {
            out.enabled = false;
        }
        for (std::size_t i = 0; i < METHODS.size() && !found; ++i) {
            if (METHODS[i] == method) {
                out.method = static_cast<scene::OutlineMethod>(i);
                found = true;
            }
        }
        if (!found) {
            return o.fail("method",
                          "must be one of hull, edges, both, none, got \"" + method + "\"");
        }
    }
    INK_TRY(o.read("width", out.width, Range{0.0, 1000.0, true, false}));
    std::size_t unit = static_cast<std::size_t>(out.unit);
    INK_TRY(o.read_choice("unit", UNITS, unit));
    out.unit = static_cast<scene::OutlineUnit>(unit);
    INK_TRY(o.read("color", out.color, Range{0.0, 1.0}));
    o.warn_unread();
    return {};
}

Result<ObjectLook> parse_look(const StyleLibrary& styles, JsonReader& in, bool always_style,
                              scene::StyleId fallback) {
    INK_TRY(in.expect_object());
    ObjectLook look;
    bool styled = always_style;
    for (auto it = in.value().begin(); it != in.value().end() && !styled; ++it) {
        styled = it.key() != "outline";
    }
    if (in.has("outline")) {
        scene::Outline outline;
        INK_TRY(parse_outline(in, "outline", outline));
        look.outline = outline;
    }
    if (styled) {
        auto style = styles.parse(in, "style", fallback);
        if (!style) {
            return style.error();
        }
        look.style = std::move(*style);
    }
    return look;
}

void apply_look(const ObjectLook& look, ecs::World& world, ecs::Entity e) {
    if (look.style) {
        look.style->apply(world, e);
    }
    if (look.outline) {
        world.emplace_or_replace<scene::Outline>(e, *look.outline);
    }
}

} // namespace ink::render
