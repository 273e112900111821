#include "report_folder.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace ink::capture {

namespace fs = std::filesystem;

ReportFolder::ReportFolder(fs::path dir, fs::path temp, bool created)
    : m_dir(std::move(dir)), m_temp(std::move(temp)), m_created(created) {}

ReportFolder::ReportFolder(ReportFolder&& other) noexcept
    : m_dir(std::move(other.m_dir)), m_temp(std::move(other.m_temp)), m_created(other.m_created),
      m_committed(other.m_committed) {
    other.m_temp.clear();
    other.m_created = false;
}

ReportFolder::~ReportFolder() {
    if (!m_temp.empty()) {
        std::error_code ec;
        fs::remove_all(m_temp, ec);
    }
    if (m_created && !m_committed) {
        std::error_code ec;
        fs::remove(m_dir, ec); // only succeeds while empty
    }
}

Result<ReportFolder> ReportFolder::open(const fs::path& dir) {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
        return error(ErrorKind::InvalidInput,
                     "--out " + dir.string() + ": exists and is not a folder");
    }
    const bool existed = fs::is_directory(dir, ec);
    fs::create_directories(dir, ec);
    if (ec) {
        return error(ErrorKind::InvalidInput,
                     "--out " + dir.string() + ": cannot create the folder (" + ec.message() + ")");
    }
    // mkdtemp in the folder itself: the final moves are renames on one file system.
    std::string pattern = (dir / ".inkwell-capture-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
        return error(ErrorKind::InvalidInput,
                     "--out " + dir.string() + ": not writable (" + std::strerror(errno) + ")");
    }
    return ReportFolder(dir, fs::path(pattern), !existed);
}

Result<void> ReportFolder::write(const std::string& name, const std::string& content) const {
    const fs::path path = m_temp / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
        return error(ErrorKind::Io, (m_dir / name).string() + ": cannot write");
    }
    return {};
}

Result<void> ReportFolder::commit(const std::vector<std::string>& files) {
    std::error_code ec;
    // An old report.json goes first: until the new one arrives the folder holds no report
    // that looks complete.
    fs::remove(m_dir / "report.json", ec);
    bool has_json = false;
    for (const std::string& name : files) {
        if (name == "report.json") {
            has_json = true;
            continue;
        }
        fs::rename(m_temp / name, m_dir / name, ec);
        if (ec) {
            return error(ErrorKind::Io, (m_dir / name).string() + ": " + ec.message());
        }
    }
    if (has_json) {
        fs::rename(m_temp / "report.json", m_dir / "report.json", ec);
        if (ec) {
            return error(ErrorKind::Io, (m_dir / "report.json").string() + ": " + ec.message());
        }
    }
    m_committed = true;
    fs::remove_all(m_temp, ec);
    m_temp.clear();
    return {};
}

std::string read_file_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

} // namespace ink::capture
