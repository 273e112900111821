#include <ink/core/paths.hpp>

#include <cstdlib>
#include <string>
#include <system_error>

namespace ink {
namespace {

std::filesystem::path executable_dir() {
    std::error_code ec;
    auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path{} : exe.parent_path();
}

// Set before main by programs built against the installed package (see paths.hpp). A function
// static, so registration from another translation unit's static initialiser is safe.
std::filesystem::path& package_data_dir() {
    static std::filesystem::path dir;
    return dir;
}

std::filesystem::path from_env_or(const char* env_name, const char* leaf) {
    if (const char* env = std::getenv(env_name); env != nullptr && *env != '\0') {
        return env;
    }
    return data_dir() / leaf;
}

} // namespace

std::filesystem::path data_dir() {
    if (!package_data_dir().empty()) {
        return package_data_dir();
    }
    // INK_EXE_TO_DATA_DIR: bin/ to share/inkwell as installed (cmake/install.cmake).
    return (executable_dir() / INK_EXE_TO_DATA_DIR).lexically_normal();
}

std::filesystem::path shader_dir() {
    return from_env_or("INK_SHADER_DIR", "shaders");
}

std::filesystem::path asset_dir() {
    return from_env_or("INK_ASSET_DIR", "assets");
}

bool set_package_data_dir(const char* dir) {
    package_data_dir() = dir;
    return true;
}

} // namespace ink
