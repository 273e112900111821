#include <ink/tools/image_file.hpp>

#include <OpenImageIO/imageio.h>

#include <system_error>
#include <unistd.h>
#include <vector>

namespace ink::tools {

Result<void> check_writable(const std::filesystem::path& path) {
    std::error_code ec;
    const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    if (!std::filesystem::is_directory(dir, ec)) {
        return error(ErrorKind::InvalidInput,
                     path.string() + ": folder " + dir.string() + " does not exist");
    }
    if (::access(dir.c_str(), W_OK) != 0) {
        return error(ErrorKind::InvalidInput, path.string() + ": folder is not writable");
    }
    if (std::filesystem::is_directory(path, ec)) {
        return error(ErrorKind::InvalidInput, path.string() + ": is a folder, not a file name");
    }
    return {};
}

Result<void> write_image_file(const std::filesystem::path& path, const gpu::HostImage& image) {
    INK_TRY(check_writable(path));
    if (gpu::format_bytes(image.format) != 4 || image.format == gpu::Format::R32Uint ||
        image.format == gpu::Format::D32Float) {
        return error(ErrorKind::Internal, "write_image_file: only 8-bit RGBA/BGRA images");
    }
    std::vector<std::uint8_t> rgba = image.bytes;
    if (image.format == gpu::Format::BGRA8Unorm || image.format == gpu::Format::BGRA8Srgb) {
        for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
            std::swap(rgba[i], rgba[i + 2]);
        }
    }
    // Same extension on the temporary name, so OpenImageIO picks the same writer.
    auto tmp =
        path.parent_path() / ("." + path.stem().string() + ".tmp" + path.extension().string());
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) {
        return error(ErrorKind::InvalidInput,
                     path.string() + ": no image writer for this extension (use .png)");
    }
    OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 4,
                         OIIO::TypeDesc::UINT8);
    if (!out->open(tmp.string(), spec)) {
        return error(ErrorKind::Io, path.string() + ": " + out->geterror());
    }
    const bool ok = out->write_image(OIIO::TypeDesc::UINT8, rgba.data());
    const bool closed = out->close();
    if (!ok || !closed) {
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        return error(ErrorKind::Io, path.string() + ": " + out->geterror());
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        return error(ErrorKind::Io, path.string() + ": " + ec.message());
    }
    return {};
}

} // namespace ink::tools
