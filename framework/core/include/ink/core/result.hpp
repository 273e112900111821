#pragma once
// Result<T>: the return type of every operation that can fail for reasons outside the program
// (missing file, bad glTF, unsupported device). Per-frame code never throws.

#include <cstdlib>
#include <string>
#include <utility>
#include <variant>

namespace ink {

/// What kind of failure an Error is; tools map it to an exit code (see exit_code()).
enum class ErrorKind {
    InvalidInput, ///< bad argument, bad file contents, refused input
    NotFound,     ///< a file or resource that does not exist
    Unsupported,  ///< the device or file needs something we do not have
    Io,           ///< reading or writing failed
    Gpu,          ///< a Vulkan call failed
    Internal,     ///< a bug or an unexpected state
    DeviceLost,   ///< the GPU device was lost (driver crash, reset, hang): nothing more can draw
};

/// Exit code of a program whose GPU device was lost (docs/errors.md).
inline constexpr int EXIT_DEVICE_LOST = 3;

/// An expected failure: what went wrong, where (file, JSON path, line) in the message.
struct Error {
    ErrorKind kind = ErrorKind::Internal;
    std::string message;

    /// Exit code for command-line tools: 2 for bad input, 1 for internal failures, 3
    /// (EXIT_DEVICE_LOST) when the GPU device was lost.
    [[nodiscard]] int exit_code() const {
        if (kind == ErrorKind::DeviceLost) {
            return EXIT_DEVICE_LOST;
        }
        return kind == ErrorKind::Internal || kind == ErrorKind::Gpu ? 1 : 2;
    }
};

/// Makes an Error; a short spelling for `return ink::error(...)`.
inline Error error(ErrorKind kind, std::string message) {
    return Error{kind, std::move(message)};
}

/// Either a value or an Error. Accessing the wrong alternative aborts.
template <class T>
class [[nodiscard]] Result {
  public:
    Result(T value) : m_data(std::in_place_index<0>, std::move(value)) {}
    Result(Error err) : m_data(std::in_place_index<1>, std::move(err)) {}

    [[nodiscard]] bool ok() const { return m_data.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { return checked_value(); }
    const T& value() const& { return const_cast<Result*>(this)->checked_value(); }
    T&& value() && { return std::move(checked_value()); }
    T* operator->() { return &checked_value(); }
    const T* operator->() const { return &const_cast<Result*>(this)->checked_value(); }
    T& operator*() & { return checked_value(); }
    const T& operator*() const& { return const_cast<Result*>(this)->checked_value(); }

    [[nodiscard]] const Error& error() const {
        if (ok()) {
            std::abort();
        }
        return std::get<1>(m_data);
    }

  private:
    T& checked_value() {
        if (!ok()) {
            std::abort();
        }
        return std::get<0>(m_data);
    }
    std::variant<T, Error> m_data;
};

/// Result of an operation with no value.
template <>
class [[nodiscard]] Result<void> {
  public:
    Result() = default;
    Result(Error err) : m_error(std::move(err)), m_failed(true) {}

    [[nodiscard]] bool ok() const { return !m_failed; }
    explicit operator bool() const { return ok(); }
    [[nodiscard]] const Error& error() const {
        if (!m_failed) {
            std::abort();
        }
        return m_error;
    }

  private:
    Error m_error;
    bool m_failed = false;
};

} // namespace ink

/// Propagates an error: evaluates a Result and returns its Error from the enclosing function.
#define INK_TRY(expr)                                                                              \
    do {                                                                                           \
        if (auto ink_try_result_ = (expr); !ink_try_result_.ok()) {                                \
            return ink_try_result_.error();                                                        \
        }                                                                                          \
    } while (false)
