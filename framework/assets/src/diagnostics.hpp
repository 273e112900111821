#pragma once
// Collects a load's errors and warnings as `file: JSON path: message` lines. The first error
// becomes the one-line Error the loader returns; the rest are logged at debug level.

#include <ink/core/result.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

namespace ink::assets::detail {

/// The JSON path "/array/index".
std::string json_path(std::string_view array, std::size_t index);

/// Errors and warnings of one load, each prefixed with the file name.
class Diagnostics {
  public:
    /// Warnings kept per load.
    static constexpr std::size_t MAX_WARNINGS = 1000;

    explicit Diagnostics(std::string file) : m_file(std::move(file)) {}

    /// Records an error at a JSON path ("" for the file as a whole).
    void error(std::string_view path, std::string_view message,
               ErrorKind kind = ErrorKind::InvalidInput);
    /// Records a warning at a JSON path; the same line twice is kept once, and past
    /// MAX_WARNINGS only a count is kept (a hostile file could make millions).
    void warn(std::string_view path, std::string_view message);

    /// Whether any error was recorded.
    [[nodiscard]] bool failed() const { return m_error_count > 0; }
    /// The first error (with its kind) and how many followed.
    [[nodiscard]] Error to_error() const;

    /// The warnings (with a closing "N more warnings" line when some were dropped).
    std::vector<std::string> take_warnings();

  private:
    [[nodiscard]] std::string format(std::string_view path, std::string_view message) const;

    std::string m_file;
    std::vector<std::string> m_errors; ///< the first few, for the message and the debug log
    std::size_t m_error_count = 0;
    ErrorKind m_first_kind = ErrorKind::InvalidInput;
    std::vector<std::string> m_warnings;
    std::unordered_set<std::string> m_seen;
    std::size_t m_dropped = 0;
};

} // namespace ink::assets::detail
