#pragma once
// Loads a glTF 2.0 file (.gltf with embedded or external buffers, or .glb) as untrusted input:
// tinygltf parses, Inkwell checks everything tinygltf does not, and no file outside the
// model's folder is ever opened. See docs/assets.md for the rules and the error format.

#include <ink/assets/load_options.hpp>
#include <ink/assets/model.hpp>
#include <ink/core/result.hpp>

#include <filesystem>

namespace ink::assets {

/// Loads and validates a glTF file. Refused input is ErrorKind::InvalidInput (a missing top
/// file NotFound, an extension we cannot honour Unsupported); the message is one line,
/// `file: JSON path: what is wrong`.
Result<Model> load_gltf(const std::filesystem::path& path, const LoadOptions& options = {});

} // namespace ink::assets
