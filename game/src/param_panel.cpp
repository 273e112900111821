#include "param_panel.hpp"

#include <ink/scene/components.hpp>
#include <ink/styles/cel_params.hpp>
#include <ink/styles/hatch_params.hpp>
#include <ink/styles/outline.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace ink::game {
namespace {

using styles::CelParams;
using styles::CombinedParams;
using styles::HatchParams;

// One editable value: how it reads and how a step changes it (false: it did not change).
struct Param {
    std::string label;
    std::function<std::string(const ecs::World&, ecs::Entity)> show;
    std::function<bool(ecs::World&, ecs::Entity, int)> step;
};

// A component's value, or the style's defaults when the object has none.
template <class C>
C value_of(const ecs::World& world, ecs::Entity e) {
    const C* c = world.try_get<C>(e);
    return c != nullptr ? *c : C{};
}

// Edits a copy; writes it back (patch, or emplace when absent) only when `f` changed it.
template <class C, class F>
bool edit(ecs::World& world, ecs::Entity e, F&& f) {
    C c = value_of<C>(world, e);
    if (!f(c)) {
        return false;
    }
    if (world.has<C>(e)) {
        world.patch<C>(e) = c;
    } else {
        world.emplace<C>(e, c);
    }
    return true;
}

bool step_count(std::uint8_t& v, int steps, int lo, int hi) {
    const auto next = static_cast<std::uint8_t>(std::clamp(int(v) + steps, lo, hi));
    const bool changed = next != v;
    v = next;
    return changed;
}

// Steps on a grid of `delta` (so repeated steps land on round values), clamped to [lo, hi].
bool step_value(float& v, int steps, float delta, float lo, float hi) {
    const float next = std::clamp(std::round(v / delta + float(steps)) * delta, lo, hi);
    const bool changed = std::abs(next - v) > 1e-6f;
    v = next;
    return changed;
}

template <class E, std::size_t N>
bool cycle(E& v, int steps) {
    const int n = static_cast<int>(N);
    const int next = ((static_cast<int>(v) + steps) % n + n) % n;
    const bool changed = next != static_cast<int>(v);
    v = static_cast<E>(next);
    return changed;
}

constexpr std::array<const char*, 3> BLEND_NAMES = {"two-tone", "table1", "six-way"};
constexpr std::array<const char*, 3> COORD_NAMES = {"uv", "object", "screen"};
constexpr std::array<const char*, 3> MODEL_NAMES = {"rgb", "hsl", "bands"};
constexpr std::array<const char*, 2> ORDER_NAMES = {"cel then hatch", "hatch then cel"};
constexpr std::array<const char*, 3> METHOD_NAMES = {"hull", "edges", "both"};

std::string hex(const glm::vec3& c) {
    const auto byte = [](float v) {
        return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    return fmt::format("#{:02X}{:02X}{:02X}", byte(c.r), byte(c.g), byte(c.b));
}

// A row that cycles an enum member of component C through `names` (static arrays).
template <class C, class E, std::size_t N>
Param enum_row(std::string label, E C::*member, const std::array<const char*, N>& names) {
    return {std::move(label),
            [member, &names](const ecs::World& w, ecs::Entity e) {
                return std::string(names[static_cast<std::size_t>(value_of<C>(w, e).*member)]);
            },
            [member](ecs::World& w, ecs::Entity e, int s) {
                return edit<C>(w, e, [&](C& p) { return cycle<E, N>(p.*member, s); });
            }};
}

void quantize_params(std::vector<Param>& out) {
    out.push_back({"shades",
                   [](const ecs::World& w, ecs::Entity e) {
                       return std::to_string(value_of<CelParams>(w, e).shades);
                   },
                   [](ecs::World& w, ecs::Entity e, int s) {
                       return edit<CelParams>(w, e, [&](CelParams& p) {
                           return step_count(p.shades, s, 1, styles::MAX_SHADES);
                       });
                   }});
    out.push_back({"dark floor",
                   [](const ecs::World& w, ecs::Entity e) {
                       return fmt::format("{:.2f}", value_of<CelParams>(w, e).dark_floor);
                   },
                   [](ecs::World& w, ecs::Entity e, int s) {
                       return edit<CelParams>(w, e, [&](CelParams& p) {
                           return step_value(p.dark_floor, s, 0.02f, 0.0f, 1.0f);
                       });
                   }});
}

// A new band count spreads the thresholds evenly and ramps the band shades from 0.3 to 1.
void respread_bands(CelParams& p) {
    const int n = p.bands;
    for (int i = 0; i < styles::MAX_BANDS; ++i) {
        p.thresholds[static_cast<std::size_t>(i)] = i + 1 < n ? float(i + 1) / float(n) : 1.0f;
        const float shade = n > 1 ? 0.3f + 0.7f * float(std::min(i, n - 1)) / float(n - 1) : 1.0f;
        p.band_colors[static_cast<std::size_t>(i)] = glm::vec3(shade);
    }
}

void band_params(const CelParams& now, std::vector<Param>& out) {
    out.push_back({"bands",
                   [](const ecs::World& w, ecs::Entity e) {
                       return std::to_string(value_of<CelParams>(w, e).bands);
                   },
                   [](ecs::World& w, ecs::Entity e, int s) {
                       return edit<CelParams>(w, e, [&](CelParams& p) {
                           if (!step_count(p.bands, s, 1, styles::MAX_BANDS)) {
                               return false;
                           }
                           respread_bands(p);
                           return true;
                       });
                   }});
    for (std::size_t i = 0; i + 1 < now.bands; ++i) {
        out.push_back({fmt::format("threshold {}", i + 1),
                       [i](const ecs::World& w, ecs::Entity e) {
                           return fmt::format("{:.2f}", value_of<CelParams>(w, e).thresholds[i]);
                       },
                       [i](ecs::World& w, ecs::Entity e, int s) {
                           return edit<CelParams>(w, e, [&](CelParams& p) {
                               // Kept increasing and inside (0, 1), as files must be.
                               const float lo = i > 0 ? p.thresholds[i - 1] + 0.01f : 0.01f;
                               const float hi =
                                   i + 2 < p.bands ? p.thresholds[i + 1] - 0.01f : 0.99f;
                               return step_value(p.thresholds[i], s, 0.05f, lo, hi);
                           });
                       }});
    }
    for (std::size_t i = 0; i < now.bands; ++i) {
        out.push_back({fmt::format("band {} shade", i + 1),
                       [i](const ecs::World& w, ecs::Entity e) {
                           return hex(value_of<CelParams>(w, e).band_colors[i]);
                       },
                       [i](ecs::World& w, ecs::Entity e, int s) {
                           return edit<CelParams>(w, e, [&](CelParams& p) {
                               // Lighter or darker by the same amount in every channel.
                               glm::vec3& c = p.band_colors[i];
                               const glm::vec3 next =
                                   glm::clamp(c + glm::vec3(0.05f * float(s)), 0.0f, 1.0f);
                               const bool changed = next != c;
                               c = next;
                               return changed;
                           });
                       }});
    }
}

void hatch_params(std::vector<Param>& out) {
    out.push_back({"hatch scale",
                   [](const ecs::World& w, ecs::Entity e) {
                       return fmt::format("{:.3g}", value_of<HatchParams>(w, e).hatch_scale);
                   },
                   [](ecs::World& w, ecs::Entity e, int s) {
                       return edit<HatchParams>(w, e, [&](HatchParams& p) {
                           // Geometric steps: the scale spans orders of magnitude.
                           const float next =
                               std::clamp(p.hatch_scale * std::pow(1.25f, float(s)), 0.05f,
                                          static_cast<float>(styles::MAX_HATCH_SCALE));
                           const bool changed = next != p.hatch_scale;
                           p.hatch_scale = next;
                           return changed;
                       });
                   }});
    out.push_back(enum_row("coords", &HatchParams::coords, COORD_NAMES));
    out.push_back(enum_row("blend", &HatchParams::blend, BLEND_NAMES));
}

void combined_params(std::vector<Param>& out) {
    out.push_back(enum_row("cel model", &CombinedParams::cel, MODEL_NAMES));
    out.push_back(enum_row("order", &CombinedParams::order, ORDER_NAMES));
}

// off -> hull -> edges -> both -> off; the Outline keeps its width and colour while off.
bool step_outline(ecs::World& w, ecs::Entity e, int s) {
    const scene::Outline* now = w.try_get<scene::Outline>(e);
    const int index = now == nullptr || !now->enabled ? 0 : 1 + static_cast<int>(now->method);
    const int next = ((index + s) % 4 + 4) % 4;
    if (next == index) {
        return false;
    }
    scene::Outline o = now != nullptr ? *now : scene::Outline{};
    o.enabled = next != 0;
    if (next != 0) {
        o.method = static_cast<scene::OutlineMethod>(next - 1);
    }
    w.emplace_or_replace<scene::Outline>(e, o);
    return true;
}

void outline_params(const ecs::World& world, ecs::Entity target, std::vector<Param>& out) {
    out.push_back({"outline",
                   [](const ecs::World& w, ecs::Entity e) {
                       const scene::Outline* o = w.try_get<scene::Outline>(e);
                       return std::string(o == nullptr || !o->enabled
                                              ? "off"
                                              : METHOD_NAMES[static_cast<std::size_t>(o->method)]);
                   },
                   step_outline});
    const scene::Outline* own = world.try_get<scene::Outline>(target);
    if (own == nullptr || !own->enabled) {
        return;
    }
    out.push_back({"outline width",
                   [](const ecs::World& w, ecs::Entity e) {
                       const scene::Outline& o = w.get<scene::Outline>(e);
                       return fmt::format("{:.3g} {}", o.width,
                                          o.unit == scene::OutlineUnit::Pixels ? "px" : "m");
                   },
                   [](ecs::World& w, ecs::Entity e, int s) {
                       scene::Outline& o = w.patch<scene::Outline>(e);
                       return o.unit == scene::OutlineUnit::Pixels
                                  ? step_value(o.width, s, 0.5f, 0.5f, styles::MAX_EDGE_WIDTH)
                                  : step_value(o.width, s, 0.005f, 0.005f, 1.0f);
                   }});
}

// The rows of an object drawn with `style`, in the order shown.
std::vector<Param> params_of(const ecs::World& world, ecs::Entity e, std::string_view style) {
    std::vector<Param> out;
    const CelParams cel = value_of<CelParams>(world, e);
    if (style == "cel-rgb" || style == "cel-hsl") {
        quantize_params(out);
    } else if (style == "cel-bands") {
        band_params(cel, out);
    } else if (style == "hatch") {
        hatch_params(out);
    } else if (style == "combined") {
        combined_params(out);
        if (value_of<CombinedParams>(world, e).cel == styles::CelModel::Bands) {
            band_params(cel, out);
        } else {
            quantize_params(out);
        }
        hatch_params(out);
    }
    outline_params(world, e, out);
    return out;
}

bool alive(const ecs::World& world, const std::optional<ecs::Entity>& e) {
    return e && world.valid(*e);
}

} // namespace

void ParamPanel::open(std::optional<ecs::Entity> target, std::string name) {
    m_open = true;
    if (target != m_target) {
        m_selected = 0;
    }
    m_target = target;
    m_name = std::move(name);
}

std::vector<PanelRow> ParamPanel::rows(const ecs::World& world, std::string_view style) const {
    std::vector<PanelRow> out;
    if (!alive(world, m_target)) {
        return out;
    }
    for (const Param& p : params_of(world, *m_target, style)) {
        out.push_back({p.label, p.show(world, *m_target)});
    }
    return out;
}

int ParamPanel::selected(const ecs::World& world, std::string_view style) const {
    const auto n = static_cast<int>(rows(world, style).size());
    return n == 0 ? 0 : std::clamp(m_selected, 0, n - 1);
}

void ParamPanel::select(const ecs::World& world, std::string_view style, int delta) {
    m_selected = selected(world, style) + delta;
    m_selected = selected(world, style);
}

std::optional<PanelRow> ParamPanel::adjust(ecs::World& world, std::string_view style, int steps) {
    if (!alive(world, m_target)) {
        return std::nullopt;
    }
    const std::vector<Param> params = params_of(world, *m_target, style);
    const int row = selected(world, style);
    if (params.empty() || !params[static_cast<std::size_t>(row)].step(world, *m_target, steps)) {
        return std::nullopt;
    }
    const Param& p = params[static_cast<std::size_t>(row)];
    return PanelRow{p.label, p.show(world, *m_target)};
}

std::vector<render::HudLine> ParamPanel::lines(const ecs::World& world,
                                               std::string_view style) const {
    using render::HudLine;
    using render::HudLineKind;
    std::vector<HudLine> out;
    if (!alive(world, m_target)) {
        out.push_back({"Style parameters", HudLineKind::Heading});
        out.push_back({"nothing under the crosshair", HudLineKind::Unavailable});
        out.push_back({"Tab: pick again   F1: close", HudLineKind::Unavailable});
        return out;
    }
    out.push_back({fmt::format("{} ({})", m_name, style), HudLineKind::Heading});
    const std::vector<PanelRow> shown = rows(world, style);
    std::size_t width = 0;
    for (const PanelRow& r : shown) {
        width = std::max(width, r.label.size());
    }
    const int chosen = selected(world, style);
    for (std::size_t i = 0; i < shown.size(); ++i) {
        const bool on = static_cast<int>(i) == chosen;
        out.push_back(
            {fmt::format("{} {:<{}}  {}", on ? '>' : ' ', shown[i].label, width, shown[i].value),
             on ? HudLineKind::Selected : HudLineKind::Normal});
    }
    out.push_back({"Up/Down: row   Left/Right: value", HudLineKind::Unavailable});
    out.push_back({"Tab: pick again   F1: close", HudLineKind::Unavailable});
    return out;
}

} // namespace ink::game
