#include "safe_fs.hpp"

#include "data_uri.hpp"

#include <climits>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <sys/stat.h>
#include <unistd.h>

namespace ink::assets::detail {
namespace {

// realpath(3) without a fixed-size buffer; empty on failure with errno set.
std::string real_path(const std::string& path) {
    std::unique_ptr<char, decltype(&std::free)> resolved(::realpath(path.c_str(), nullptr),
                                                         &std::free);
    return resolved ? std::string(resolved.get()) : std::string();
}

std::string errno_text(int err) {
    return std::strerror(err);
}

} // namespace

bool is_data_uri(std::string_view uri) {
    constexpr std::string_view DATA = "data:";
    if (uri.size() < DATA.size()) {
        return false;
    }
    for (std::size_t i = 0; i < DATA.size(); ++i) {
        char c = uri[i];
        if (c >= 'A' && c <= 'Z') {
            c = static_cast<char>(c - 'A' + 'a');
        }
        if (c != DATA[i]) {
            return false;
        }
    }
    return true;
}

std::string percent_decode(std::string_view uri) {
    std::string out;
    out.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%' && i + 2 < uri.size() && hex_value(uri[i + 1]) >= 0 &&
                   hex_value(uri[i + 2]) >= 0) {
            out += static_cast<char>(hex_value(uri[i + 1]) * 16 + hex_value(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

Result<std::string> check_relative_uri(std::string_view uri) {
    if (uri.empty()) {
        return ink::error(ErrorKind::InvalidInput, "empty URI");
    }
    // A colon before the first slash reads as a URI scheme (RFC 3986): file:, http:, and
    // Windows drive letters alike. Stricter than the RFC, on purpose.
    const std::size_t colon = uri.find(':');
    const std::size_t slash = uri.find('/');
    if (colon != std::string_view::npos && (slash == std::string_view::npos || colon < slash)) {
        return ink::error(ErrorKind::InvalidInput,
                          "URI has a scheme (" + std::string(uri.substr(0, colon)) +
                              ":); only relative file paths and data: URIs are allowed");
    }
    std::string decoded = percent_decode(uri);
    INK_TRY(check_relative_path(decoded));
    return decoded;
}

Result<void> check_relative_path(std::string_view path) {
    if (path.empty()) {
        return ink::error(ErrorKind::InvalidInput, "empty path");
    }
    if (path.find('\0') != std::string_view::npos) {
        return ink::error(ErrorKind::InvalidInput, "path contains a NUL byte");
    }
    if (path.front() == '/' || path.front() == '\\') {
        return ink::error(ErrorKind::InvalidInput,
                          "absolute path; only paths relative to the model's folder are allowed");
    }
    int depth = 0;
    std::size_t begin = 0;
    while (begin <= path.size()) {
        std::size_t end = path.find('/', begin);
        if (end == std::string_view::npos) {
            end = path.size();
        }
        const std::string_view part = path.substr(begin, end - begin);
        if (part == "..") {
            if (--depth < 0) {
                return ink::error(ErrorKind::InvalidInput, "path leaves the model's folder");
            }
        } else if (!part.empty() && part != ".") {
            ++depth;
        }
        begin = end + 1;
    }
    if (depth == 0) {
        return ink::error(ErrorKind::InvalidInput, "path names the model's folder itself");
    }
    return {};
}

FolderJail::FolderJail(std::string root) : m_root(std::move(root)) {
    m_prefix = m_root.ends_with('/') ? m_root : m_root + '/';
}

Result<FolderJail> FolderJail::create(const std::filesystem::path& folder) {
    std::string canonical = real_path(folder.string());
    if (canonical.empty()) {
        const int err = errno;
        return ink::error(err == ENOENT ? ErrorKind::NotFound : ErrorKind::Io,
                          folder.string() + ": " + errno_text(err));
    }
    return FolderJail(std::move(canonical));
}

bool FolderJail::inside(std::string_view canonical) const {
    return canonical.size() > m_prefix.size() && canonical.starts_with(m_prefix);
}

Result<std::filesystem::path> FolderJail::resolve(std::string_view relative) const {
    INK_TRY(check_relative_path(relative));
    const std::string joined = m_prefix + std::string(relative);
    const std::string canonical = real_path(joined);
    if (canonical.empty()) {
        const int err = errno;
        if (err == ENOENT || err == ENOTDIR) {
            return ink::error(ErrorKind::NotFound, "file not found");
        }
        return ink::error(ErrorKind::InvalidInput, "cannot resolve: " + errno_text(err));
    }
    if (!inside(canonical)) {
        return ink::error(ErrorKind::InvalidInput,
                          "resolves outside the model's folder (through a symlink)");
    }
    struct stat st {};
    if (::stat(canonical.c_str(), &st) != 0) {
        return ink::error(ErrorKind::NotFound, "file not found");
    }
    if (!S_ISREG(st.st_mode)) {
        return ink::error(ErrorKind::InvalidInput,
                          S_ISDIR(st.st_mode) ? "names a directory, not a file"
                                              : "not a regular file (FIFO, device or socket)");
    }
    return std::filesystem::path(canonical);
}

Result<std::filesystem::path> FolderJail::resolve_joined(std::string_view joined) const {
    if (!joined.starts_with(m_prefix)) {
        return ink::error(ErrorKind::InvalidInput, "path outside the model's folder");
    }
    return resolve(joined.substr(m_prefix.size()));
}

Result<std::vector<unsigned char>> read_regular_file(const std::filesystem::path& path,
                                                     std::uint64_t max_bytes,
                                                     const OpenObserver& on_open) {
    const std::string name = path.string();
    struct stat before {};
    if (::stat(name.c_str(), &before) != 0) {
        const int err = errno;
        return ink::error(err == ENOENT ? ErrorKind::NotFound : ErrorKind::Io, errno_text(err));
    }
    // Decided before opening: opening a FIFO or a device can block or have side effects.
    if (!S_ISREG(before.st_mode)) {
        return ink::error(ErrorKind::InvalidInput, S_ISDIR(before.st_mode)
                                                       ? "is a directory, not a file"
                                                       : "not a regular file");
    }
    if (static_cast<std::uint64_t>(before.st_size) > max_bytes) {
        return ink::error(ErrorKind::InvalidInput, "file is " + std::to_string(before.st_size) +
                                                       " bytes, over the " +
                                                       std::to_string(max_bytes) + "-byte limit");
    }
    if (on_open) {
        on_open(path);
    }
    const int fd = ::open(name.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY);
    if (fd < 0) {
        const int err = errno;
        return ink::error(err == ELOOP ? ErrorKind::InvalidInput : ErrorKind::Io,
                          err == ELOOP ? "is a symlink" : errno_text(err));
    }
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    // The file may have been swapped between stat and open: check what was actually opened.
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_dev != before.st_dev ||
        st.st_ino != before.st_ino) {
        return ink::error(ErrorKind::InvalidInput, "file changed while being opened");
    }
    if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
        return ink::error(ErrorKind::InvalidInput, "file over the size limit");
    }
    std::vector<unsigned char> bytes(static_cast<std::size_t>(st.st_size));
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n <= 0) {
            return ink::error(ErrorKind::Io, n < 0 ? errno_text(errno) : "file shrank while read");
        }
        done += static_cast<std::size_t>(n);
    }
    return bytes;
}

} // namespace ink::assets::detail
