#pragma once
// F1's panel: the style parameters of one object, edited live. Up / Down choose a row, Left /
// Right change its value, Tab picks the object under the crosshair again, F1 closes. The rows
// follow the object's style as drawn now (cel shades, bands and thresholds, hatch scale,
// coordinates and blend, combined's cel model and order) and its outline; edits write the
// style's parameter components, which the number keys keep. See docs/game.md.

#include <ink/ecs/world.hpp>
#include <ink/render/hud.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ink::game {

/// One row as shown.
struct PanelRow {
    std::string label;
    std::string value;
};

/// The panel's state; the caller picks the object and names its style.
class ParamPanel {
  public:
    [[nodiscard]] bool is_open() const { return m_open; }
    /// Opens on `target` (nullopt: nothing under the crosshair), called `name`.
    void open(std::optional<ecs::Entity> target, std::string name);
    void close() { m_open = false; }
    /// The object edited (nullopt: none).
    [[nodiscard]] std::optional<ecs::Entity> target() const { return m_target; }
    [[nodiscard]] const std::string& target_name() const { return m_name; }

    /// The rows of the target drawn with `style` (empty without a target).
    [[nodiscard]] std::vector<PanelRow> rows(const ecs::World& world, std::string_view style) const;
    /// Moves the selection by `delta` rows (clamped).
    void select(const ecs::World& world, std::string_view style, int delta);
    /// The selected row, clamped to the rows there are now.
    [[nodiscard]] int selected(const ecs::World& world, std::string_view style) const;
    /// Changes the selected value by `steps` (Right +1, Left -1); the row as it is after,
    /// nullopt when nothing changed (at the end of its range, or no row).
    std::optional<PanelRow> adjust(ecs::World& world, std::string_view style, int steps);

    /// The HUD text: a heading, the rows (the selected one highlighted), the keys.
    [[nodiscard]] std::vector<render::HudLine> lines(const ecs::World& world,
                                                     std::string_view style) const;

  private:
    bool m_open = false;
    std::optional<ecs::Entity> m_target;
    std::string m_name;
    int m_selected = 0;
};

} // namespace ink::game
