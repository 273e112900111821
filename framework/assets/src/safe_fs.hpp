#pragma once
// File access for untrusted models: every URI resolves inside the model's folder or is refused
// before anything is opened; only regular files are read, with a size limit.

#include <ink/core/result.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace ink::assets::detail {

/// Observer called with each resolved path just before it is opened.
using OpenObserver = std::function<void(const std::filesystem::path&)>;

/// Whether a URI is a data: URI (case-insensitive scheme).
bool is_data_uri(std::string_view uri);

/// Decodes %XX escapes the way tinygltf does before it asks for a file (and '+' as a space,
/// a tinygltf quirk we mirror so both agree on the name).
std::string percent_decode(std::string_view uri);

/// Checks a non-data URI lexically and returns it percent-decoded. Refuses (InvalidInput) a
/// scheme such as file: or http:, an absolute path, a NUL byte, and `..` leaving the folder.
Result<std::string> check_relative_uri(std::string_view uri);

/// Checks an already decoded path lexically: relative, no NUL, no `..` leaving the folder.
Result<void> check_relative_path(std::string_view path);

/// The model's folder; resolves relative paths inside it and nowhere else.
class FolderJail {
  public:
    /// A jail rooted at an existing folder (canonicalised: symlinks resolved).
    static Result<FolderJail> create(const std::filesystem::path& folder);

    /// Resolves a decoded relative path (check_relative_path): lexically inside the folder, then
    /// (symlinks resolved) still inside it, then a regular file. NotFound when missing,
    /// InvalidInput otherwise.
    [[nodiscard]] Result<std::filesystem::path> resolve(std::string_view relative) const;

    /// Resolves a path tinygltf built by joining the folder and a URI; anything not under the
    /// folder (tinygltf's fallback to the current directory, for one) is refused.
    [[nodiscard]] Result<std::filesystem::path> resolve_joined(std::string_view joined) const;

    /// The canonical folder, without a trailing slash (except for "/").
    [[nodiscard]] const std::string& root() const { return m_root; }

  private:
    explicit FolderJail(std::string root);
    [[nodiscard]] bool inside(std::string_view canonical) const;

    std::string m_root;
    std::string m_prefix; ///< m_root with a trailing slash
};

/// Reads a whole regular file: opened without following a final symlink, without blocking
/// (FIFOs), checked again after opening (type, identity, size <= max_bytes).
Result<std::vector<unsigned char>> read_regular_file(const std::filesystem::path& path,
                                                     std::uint64_t max_bytes,
                                                     const OpenObserver& on_open);

} // namespace ink::assets::detail
