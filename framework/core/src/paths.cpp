#include <ink/core/paths.hpp>

#include <cstdlib>
#include <system_error>

namespace ink {
namespace {

std::filesystem::path executable_dir() {
    std::error_code ec;
    auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path{} : exe.parent_path();
}

std::filesystem::path pick(const char* env_name, const char* built_in, const char* relative) {
    if (const char* env = std::getenv(env_name); env != nullptr && *env != '\0') {
        return env;
    }
    std::error_code ec;
    if (std::filesystem::is_directory(built_in, ec)) {
        return built_in;
    }
    return executable_dir() / relative;
}

} // namespace

std::filesystem::path shader_dir() {
    return pick("INK_SHADER_DIR", INK_BUILD_SHADER_DIR, "../shaders");
}

std::filesystem::path asset_dir() {
    return pick("INK_ASSET_DIR", INK_SOURCE_ASSET_DIR, "../assets");
}

} // namespace ink
