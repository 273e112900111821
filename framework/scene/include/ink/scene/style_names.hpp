#pragma once
// The names users write for shading models ("plain", "cel-hsl", ...): in levels, glTF extras,
// presets and on the command line. One table for all of them.

#include <ink/scene/components.hpp>

#include <array>
#include <optional>
#include <string_view>

namespace ink::scene {

/// Names indexed by ShadingModel.
inline constexpr std::array<std::string_view, SHADING_MODEL_COUNT> SHADING_MODEL_NAMES = {
    "plain", "cel-rgb", "cel-hsl", "cel-bands", "hatch", "combined"};

/// The name of a shading model ("" for an out-of-range value).
constexpr std::string_view shading_model_name(ShadingModel model) {
    const auto i = static_cast<std::size_t>(model);
    return i < SHADING_MODEL_NAMES.size() ? SHADING_MODEL_NAMES[i] : std::string_view{};
}

/// The shading model with this name.
constexpr std::optional<ShadingModel> shading_model_named(std::string_view name) {
    for (std::size_t i = 0; i < SHADING_MODEL_NAMES.size(); ++i) {
        if (SHADING_MODEL_NAMES[i] == name) {
            return static_cast<ShadingModel>(i);
        }
    }
    return std::nullopt;
}

} // namespace ink::scene
