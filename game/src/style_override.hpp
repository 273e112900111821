#pragma once
// The number keys' looks: 1-6 give every object one style (plain, cel-rgb, cel-hsl, cel-bands,
// hatch, combined) keeping its own parameter components, 0 gives each object its own style
// again. A style no plugin registers draws as the default style, with one warning naming it.
// The only place of the game that writes scene::Style after loading.

#include <ink/ecs/world.hpp>
#include <ink/render/style_library.hpp>
#include <ink/scene/components.hpp>

#include <array>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace ink::game {

/// The styles of keys 1-6, by name (those not registered yet fall back).
inline constexpr std::array<std::string_view, 6> KEY_STYLES = {"plain",     "cel-rgb", "cel-hsl",
                                                               "cel-bands", "hatch",   "combined"};

/// Remembers the level's own styles and switches every object between them and one style.
class StyleOverride {
  public:
    /// Key 0: each object's own style.
    static constexpr int LEVEL_STYLES = -1;

    /// Records the style of every renderable (call once after loading).
    void capture(ecs::World& world);
    /// `choice` in [0, KEY_STYLES.size()): that style on every object; LEVEL_STYLES: each
    /// object's own. Objects keep their parameter components (shades, bands, ...).
    void apply(ecs::World& world, const render::StyleLibrary& styles, int choice);
    /// The choice last applied.
    [[nodiscard]] int choice() const { return m_choice; }
    /// Names of the styles drawn now, for the HUD.
    [[nodiscard]] std::vector<std::string> styles_in_use(ecs::World& world,
                                                         const render::StyleLibrary& styles) const;
    /// Styles chosen so far that no plugin registers (each warned about once).
    [[nodiscard]] const std::set<std::string>& fallbacks() const { return m_warned; }

  private:
    std::unordered_map<std::uint32_t, std::optional<scene::Style>> m_own; ///< by entity index
    std::vector<ecs::Entity> m_objects;
    std::set<std::string> m_warned;
    int m_choice = LEVEL_STYLES;
};

/// The style choice of a number key: 1-6 -> 0-5, 0 -> LEVEL_STYLES; nullopt for other keys.
std::optional<int> style_choice_of_key(int digit);

} // namespace ink::game
