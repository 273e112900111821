#pragma once
// The report folder: files are written into a hidden temporary folder inside DIR and moved
// into DIR only when all of them exist, report.json last, so a report.json in DIR always
// belongs to a complete report. On failure (or destruction before commit()) the temporary
// folder is removed.

#include <ink/core/result.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace ink::capture {

/// A report being written.
class ReportFolder {
  public:
    /// Creates `dir` (and its parents) when missing and a temporary folder inside it. Errors
    /// (InvalidInput: exit 2) name the folder and the reason.
    static Result<ReportFolder> open(const std::filesystem::path& dir);
    ReportFolder(ReportFolder&& other) noexcept;
    ReportFolder& operator=(ReportFolder&&) = delete;
    ReportFolder(const ReportFolder&) = delete;
    ReportFolder& operator=(const ReportFolder&) = delete;
    /// Removes the temporary folder unless commit() succeeded (and the report folder too when
    /// open() created it and it is still empty).
    ~ReportFolder();

    /// Where the files are written until commit().
    [[nodiscard]] const std::filesystem::path& temp() const { return m_temp; }
    /// The report folder.
    [[nodiscard]] const std::filesystem::path& dir() const { return m_dir; }
    /// Writes a text file into the temporary folder.
    Result<void> write(const std::string& name, const std::string& content) const;
    /// Moves `files` (names in the temporary folder) into the folder in order; report.json,
    /// wherever it is listed, is removed from the folder first and moved in last.
    Result<void> commit(const std::vector<std::string>& files);

  private:
    ReportFolder(std::filesystem::path dir, std::filesystem::path temp, bool created);
    std::filesystem::path m_dir;
    std::filesystem::path m_temp;
    bool m_created = false; // open() made m_dir
    bool m_committed = false;
};

struct CaptureResult;

/// Writes every report file (screenshots, contact sheet, CSV, HTML, JSON) into the folder's
/// temporary place and moves them into its folder.
Result<void> write_report(ReportFolder& folder, const CaptureResult& result);

/// Reads a whole file as bytes ("" when it cannot be read).
std::string read_file_bytes(const std::filesystem::path& path);

} // namespace ink::capture
