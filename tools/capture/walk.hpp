#pragma once
// The capture's walk: the sample game's controller playing a walk script through a glTF level
// from its spawn point, one fixed step (1/64 s) at a time, exactly as inkwell-game would.

#include <ink/assets/model.hpp>
#include <ink/core/result.hpp>
#include <ink/scene/components.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace ink::capture {

/// The walk script beside a level: <level stem>.walk in the level's folder ("" when there is
/// none).
std::filesystem::path walk_beside(const std::filesystem::path& level);

/// The eye's transform (position and view, the camera's -Z ahead) after each fixed step of
/// `script` played from the level's spawn point. Errors name the file (no spawn point, a bad
/// script line); a script that ends at once is an error too.
Result<std::vector<scene::Transform>> simulate_walk(const assets::Model& level,
                                                    const std::string& level_name,
                                                    const std::filesystem::path& script);

} // namespace ink::capture
