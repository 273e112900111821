#pragma once
// Writing read-back frames to image files through OpenImageIO.

#include <ink/core/result.hpp>
#include <ink/gpu/readback.hpp>

#include <filesystem>

namespace ink::tools {

/// Writes an RGBA8/BGRA8 image as PNG (or any format OpenImageIO writes, by extension).
/// The file appears complete or not at all (written to a temporary name, then renamed).
Result<void> write_image_file(const std::filesystem::path& path, const gpu::HostImage& image);

/// Whether a file can be created at `path` (its folder exists and is writable); the error names
/// the path and the reason.
Result<void> check_writable(const std::filesystem::path& path);

} // namespace ink::tools
