#include "style_override.hpp"

#include <ink/core/log.hpp>

#include <algorithm>

namespace ink::game {

std::optional<int> style_choice_of_key(int digit) {
    if (digit == 0) {
        return StyleOverride::LEVEL_STYLES;
    }
    if (digit >= 1 && digit <= static_cast<int>(KEY_STYLES.size())) {
        return digit - 1;
    }
    return std::nullopt;
}

void StyleOverride::capture(ecs::World& world) {
    m_objects.clear();
    m_own.clear();
    m_choice = LEVEL_STYLES;
    world.view<const scene::Renderable>().each([&](ecs::Entity e, const scene::Renderable&) {
        m_objects.push_back(e);
        const scene::Style* s = world.try_get<scene::Style>(e);
        m_own[e.index()] = s != nullptr ? std::optional<scene::Style>(*s) : std::nullopt;
    });
}

void StyleOverride::apply(ecs::World& world, const render::StyleLibrary& styles, int choice) {
    m_choice = choice;
    scene::StyleId chosen = scene::DEFAULT_STYLE;
    if (choice != LEVEL_STYLES) {
        const std::string name(KEY_STYLES.at(static_cast<std::size_t>(choice)));
        if (const auto id = styles.id_named(name)) {
            chosen = *id;
        } else if (m_warned.insert(name).second) {
            log::warn("game", "style '{}' is not registered (registered: {}): drawn as {}", name,
                      styles.name_list(), styles.name_of(scene::DEFAULT_STYLE));
        }
    }
    for (const ecs::Entity e : m_objects) {
        if (!world.valid(e)) {
            continue;
        }
        const std::optional<scene::Style>& own = m_own[e.index()];
        if (choice == LEVEL_STYLES) {
            if (own) {
                world.emplace_or_replace<scene::Style>(e, *own);
            } else {
                world.remove<scene::Style>(e);
            }
            continue;
        }
        world.emplace_or_replace<scene::Style>(e, scene::Style{chosen});
    }
}

std::vector<std::string> StyleOverride::styles_in_use(ecs::World& world,
                                                      const render::StyleLibrary& styles) const {
    std::vector<std::string> names;
    for (const ecs::Entity e : m_objects) {
        const scene::Style* s = world.valid(e) ? world.try_get<scene::Style>(e) : nullptr;
        const std::string name(styles.name_of(s != nullptr ? s->id : scene::DEFAULT_STYLE));
        if (std::find(names.begin(), names.end(), name) == names.end()) {
            names.push_back(name);
        }
    }
    return names;
}

} // namespace ink::game
