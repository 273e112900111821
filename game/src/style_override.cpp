#include "style_override.hpp"

#include <ink/core/log.hpp>
#include <ink/scene/style_names.hpp>

#include <algorithm>

namespace ink::game {

std::optional<int> style_choice_of_key(int digit) {
    if (digit == 0) {
        return StyleOverride::LEVEL_STYLES;
    }
    if (digit >= 1 && digit <= scene::SHADING_MODEL_COUNT) {
        return digit - 1;
    }
    return std::nullopt;
}

void StyleOverride::capture(ecs::World& world, const render::StyleLibrary& styles) {
    m_objects.clear();
    m_own.clear();
    world.view<const scene::Renderable>().each([&](ecs::Entity e, const scene::Renderable&) {
        m_objects.push_back(e);
        const scene::Style* s = world.try_get<scene::Style>(e);
        m_own[e.index()] = s != nullptr ? std::optional<scene::Style>(*s) : std::nullopt;
    });
    apply(world, styles, LEVEL_STYLES);
}

void StyleOverride::apply(ecs::World& world, const render::StyleLibrary& styles, int choice) {
    m_choice = choice;
    std::set<std::string> missing;
    for (const ecs::Entity e : m_objects) {
        if (!world.valid(e)) {
            continue;
        }
        const std::optional<scene::Style>& own = m_own[e.index()];
        if (choice == LEVEL_STYLES && !own) {
            world.remove<scene::Style>(e);
            continue;
        }
        scene::Style s = own.value_or(scene::Style{});
        if (choice != LEVEL_STYLES) {
            s.model = static_cast<scene::ShadingModel>(choice);
        }
        if (styles.find(s.model) == nullptr) {
            const std::string name(scene::shading_model_name(s.model));
            if (m_warned.insert(name).second) {
                missing.insert(name);
            }
            s.model = scene::ShadingModel::Plain;
        }
        world.emplace_or_replace<scene::Style>(e, s);
    }
    if (!missing.empty()) {
        std::string list;
        for (const std::string& n : missing) {
            list += (list.empty() ? "" : ", ") + n;
        }
        log::warn("game", "style{} {} not built yet: drawn plain until {} registered",
                  missing.size() > 1 ? "s" : "", list, missing.size() > 1 ? "they are" : "it is");
    }
}

std::vector<std::string> StyleOverride::styles_in_use(ecs::World& world) const {
    std::vector<std::string> names;
    for (const ecs::Entity e : m_objects) {
        const scene::Style* s = world.valid(e) ? world.try_get<scene::Style>(e) : nullptr;
        const std::string name(
            scene::shading_model_name(s != nullptr ? s->model : scene::ShadingModel::Plain));
        if (std::find(names.begin(), names.end(), name) == names.end()) {
            names.push_back(name);
        }
    }
    return names;
}

} // namespace ink::game
