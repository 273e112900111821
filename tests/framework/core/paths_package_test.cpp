// A program compiled with INK_PACKAGE_DATA_DIR (what InkwellConfig.cmake gives the package's
// users) has that folder registered before main by <ink/core/paths.hpp> alone.
#include <ink/core/paths.hpp>

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

TEST(PathsPackage, IncludingTheHeaderRegistersThePackageFolderBeforeMain) {
    ::unsetenv("INK_SHADER_DIR");
    ::unsetenv("INK_ASSET_DIR");
    EXPECT_EQ(ink::data_dir(), std::filesystem::path("/pkg/prefix/share/inkwell"));
    EXPECT_EQ(ink::shader_dir(), std::filesystem::path("/pkg/prefix/share/inkwell/shaders"));
    EXPECT_EQ(ink::asset_dir(), std::filesystem::path("/pkg/prefix/share/inkwell/assets"));
}

} // namespace
