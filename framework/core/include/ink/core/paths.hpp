#pragma once
// Where the runtime finds compiled shaders and Inkwell's assets. Nothing here names Inkwell's
// source or build tree: the build tree is laid out like an install (bin/ next to
// share/inkwell/), and a program built against the installed package registers the package's
// data folder (below), so an installed Inkwell reads only its own prefix (docs/install.md).

#include <filesystem>

namespace ink {

/// Inkwell's data folder (shaders/ and assets/): the installed package's when a program built
/// against it registered one, else <executable dir>/../share/inkwell (build tree and install).
std::filesystem::path data_dir();

/// Folder holding *.spv: $INK_SHADER_DIR, else data_dir()/shaders.
std::filesystem::path shader_dir();

/// Folder holding Inkwell's assets (levels, scenes, tams, styles): $INK_ASSET_DIR, else
/// data_dir()/assets.
std::filesystem::path asset_dir();

/// Makes `dir` the folder data_dir() returns ("" clears it); returns true. Programs built
/// against the installed package call it before main (below).
bool set_package_data_dir(const char* dir);

} // namespace ink

// InkwellConfig.cmake defines INK_PACKAGE_DATA_DIR (<prefix>/share/inkwell, wherever the prefix
// is found) for programs built against the installed package, and only for them: Inkwell's own
// libraries never see it.
#ifdef INK_PACKAGE_DATA_DIR
namespace ink::detail {
/// Registers the installed package's data folder during static initialisation.
inline const bool package_data_dir_registered = ::ink::set_package_data_dir(INK_PACKAGE_DATA_DIR);
} // namespace ink::detail
#endif
