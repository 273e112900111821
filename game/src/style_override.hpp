#pragma once
// The number keys' looks: 1-6 give every object one style (plain, cel-rgb, cel-hsl, cel-bands,
// hatch, combined) with the level's own parameters, 0 gives each object its own again. A style
// that is not built (no program in the style library) falls back to plain, with one warning
// naming it. The only place of the game that writes scene::Style.

#include <ink/ecs/world.hpp>
#include <ink/render/style_library.hpp>
#include <ink/scene/components.hpp>

#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace ink::game {

/// Remembers the level's own looks and switches every object between them and one style.
class StyleOverride {
  public:
    /// Key 0: each object's own style.
    static constexpr int LEVEL_STYLES = -1;

    /// Records the style of every renderable (call once after loading), then applies the
    /// level's own looks with the plain fallback.
    void capture(ecs::World& world, const render::StyleLibrary& styles);
    /// `choice` in [0, SHADING_MODEL_COUNT): that style on every object; LEVEL_STYLES: each
    /// object's own. Objects keep their other style parameters (shades, bands, ...).
    void apply(ecs::World& world, const render::StyleLibrary& styles, int choice);
    /// The choice last applied.
    [[nodiscard]] int choice() const { return m_choice; }
    /// Names of the styles drawn now (after fallback), for the HUD.
    [[nodiscard]] std::vector<std::string> styles_in_use(ecs::World& world) const;
    /// Styles that fell back to plain so far (each warned about once).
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
