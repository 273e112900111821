#pragma once
// Where the runtime finds compiled shaders and the repository's assets.

#include <filesystem>

namespace ink {

/// Folder holding *.spv: $INK_SHADER_DIR, else the build tree's shaders/ folder, else
/// <executable dir>/../shaders.
std::filesystem::path shader_dir();

/// Folder holding Inkwell's assets (levels, models, tams, styles): $INK_ASSET_DIR, else the
/// source tree's assets/ folder, else <executable dir>/../assets.
std::filesystem::path asset_dir();

} // namespace ink
