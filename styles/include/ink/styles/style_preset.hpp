#pragma once
// Named style presets: JSON files under assets/styles/ that fill a scene::Style. The format is
// described in docs/styles.md ("Presets"). Errors name the file, the key and what is wrong;
// unknown keys are warned about and ignored.

#include <ink/core/result.hpp>
#include <ink/scene/components.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ink::styles {

/// Parses a preset from JSON text. `source` (usually the file path) starts every error and
/// warning; warnings (unknown keys) are logged and, when `warnings` is given, appended to it.
Result<scene::Style> parse_style_preset(std::string_view json_text, std::string_view source,
                                        std::vector<std::string>* warnings = nullptr);
/// Reads and parses a preset file.
Result<scene::Style> load_style_preset(const std::filesystem::path& path,
                                       std::vector<std::string>* warnings = nullptr);

/// Folder of the shipped presets: asset_dir()/styles.
std::filesystem::path style_preset_dir();
/// Path of the preset called `name` (file stem) in `dir`.
std::filesystem::path style_preset_path(std::string_view name,
                                        const std::filesystem::path& dir = style_preset_dir());
/// Stems of the *.json presets in `dir`, sorted; empty when the folder does not exist.
std::vector<std::string> style_preset_names(const std::filesystem::path& dir = style_preset_dir());

} // namespace ink::styles
