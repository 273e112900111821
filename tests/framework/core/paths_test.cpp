// Where shaders and assets are looked up: the build tree is laid out like an install, the
// environment overrides, a registered package folder wins over the executable's.
#include <ink/core/paths.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;

// Unsets an environment variable for one test and restores it after.
class EnvUnset {
  public:
    explicit EnvUnset(const char* name) : m_name(name) {
        if (const char* v = std::getenv(name)) {
            m_value = v;
            m_had = true;
        }
        ::unsetenv(name);
    }
    ~EnvUnset() {
        if (m_had) {
            ::setenv(m_name, m_value.c_str(), 1);
        } else {
            ::unsetenv(m_name);
        }
    }
    EnvUnset(const EnvUnset&) = delete;
    EnvUnset& operator=(const EnvUnset&) = delete;

  private:
    const char* m_name;
    std::string m_value;
    bool m_had = false;
};

TEST(Paths, TheBuildTreeIsLaidOutLikeAnInstallNextToBin) {
    EnvUnset shaders("INK_SHADER_DIR");
    EnvUnset assets("INK_ASSET_DIR");
    const fs::path data = fs::path(INK_BINARY_DIR) / "share" / "inkwell";
    EXPECT_EQ(fs::weakly_canonical(ink::data_dir()), fs::weakly_canonical(data));
    EXPECT_EQ(ink::shader_dir(), ink::data_dir() / "shaders");
    EXPECT_EQ(ink::asset_dir(), ink::data_dir() / "assets");
    // The build tree's assets are the source tree's, through a link made at configure time.
    EXPECT_TRUE(fs::is_regular_file(ink::asset_dir() / "styles" / "cel-hsl-paper.json"));
    EXPECT_EQ(fs::canonical(ink::asset_dir()), fs::canonical(fs::path(INK_SOURCE_DIR) / "assets"));
}

TEST(Paths, TheEnvironmentOverridesEachFolder) {
    EnvUnset shaders("INK_SHADER_DIR");
    EnvUnset assets("INK_ASSET_DIR");
    ::setenv("INK_SHADER_DIR", "/elsewhere/spv", 1);
    EXPECT_EQ(ink::shader_dir(), fs::path("/elsewhere/spv"));
    EXPECT_EQ(ink::asset_dir(), ink::data_dir() / "assets") << "each variable alone";
    ::setenv("INK_ASSET_DIR", "/elsewhere/assets", 1);
    EXPECT_EQ(ink::asset_dir(), fs::path("/elsewhere/assets"));
    ::setenv("INK_SHADER_DIR", "", 1);
    EXPECT_EQ(ink::shader_dir(), ink::data_dir() / "shaders") << "an empty value is unset";
}

TEST(Paths, ARegisteredPackageFolderWinsOverTheExecutablesFolderUntilCleared) {
    EnvUnset shaders("INK_SHADER_DIR");
    EnvUnset assets("INK_ASSET_DIR");
    const fs::path beside_exe = ink::data_dir();
    EXPECT_TRUE(ink::set_package_data_dir("/opt/inkwell/share/inkwell"));
    EXPECT_EQ(ink::data_dir(), fs::path("/opt/inkwell/share/inkwell"));
    EXPECT_EQ(ink::shader_dir(), fs::path("/opt/inkwell/share/inkwell/shaders"));
    EXPECT_EQ(ink::asset_dir(), fs::path("/opt/inkwell/share/inkwell/assets"));
    ::setenv("INK_SHADER_DIR", "/elsewhere/spv", 1);
    EXPECT_EQ(ink::shader_dir(), fs::path("/elsewhere/spv")) << "the environment still wins";
    ink::set_package_data_dir("");
    EXPECT_EQ(ink::data_dir(), beside_exe);
}

} // namespace
