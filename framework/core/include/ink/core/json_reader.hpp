#pragma once
// JsonReader: reads the keys of one JSON object (a level object, a glTF node's extras, a style
// preset) with typed, range-checked getters. Every error is one line naming the file, the JSON
// pointer of the key and what is wrong: "demo.json: /objects/2/shades: must be an integer from
// 1 to 16, got 2.7". Values are never clamped or truncated silently. Keys nobody read can be
// reported as warnings, so a misspelt key is seen.

#include <ink/core/result.hpp>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace ink {

/// An interval a number must lie in; open ends exclude their bound.
struct Range {
    double lo = 0.0;
    double hi = 0.0;
    bool open_lo = false;
    bool open_hi = false;

    [[nodiscard]] bool contains(double v) const {
        return (open_lo ? v > lo : v >= lo) && (open_hi ? v < hi : v <= hi);
    }
    /// "[0, 1]", "(0, 1000]": what people read in messages (shortest round-trip digits).
    [[nodiscard]] std::string str() const;
};

/// The shortest decimal text that reads back as `v` ("0.12", "1e+12", "nan").
std::string format_number(double v);

/// A JSON value shortened for messages.
std::string quote_json(const nlohmann::json& v);

/// Reads one JSON object's keys. Cheap to copy; refers to the JSON it was made from.
class JsonReader {
  public:
    /// Where each key of an object read by several readers came from: relative pointer of the
    /// key ("/shades", "/outline/width") to the absolute pointer of the object that set it. For
    /// values merged from several objects (a glTF node inheriting its parent's extras).
    using Origins = std::map<std::string, std::string, std::less<>>;

    /// `object` must outlive the reader. `file` and `pointer` start every message; `warnings`
    /// (optional) collects unknown-key warnings, which are logged instead when it is null.
    JsonReader(const nlohmann::json& object, std::string file, std::string pointer,
               std::vector<std::string>* warnings = nullptr);

    /// Fails unless the value is a JSON object (call before reading keys).
    [[nodiscard]] Result<void> expect_object() const;
    /// Attributes keys to the objects they came from (see Origins).
    void set_origins(std::shared_ptr<const Origins> origins) { m_origins = std::move(origins); }

    [[nodiscard]] const nlohmann::json& value() const { return *m_json; }
    [[nodiscard]] const std::string& file() const { return m_file; }
    [[nodiscard]] bool has(std::string_view key) const;
    /// The value of a key (nullptr when absent); marks it read.
    const nlohmann::json* find(std::string_view key);
    /// The JSON pointer of a key, for messages.
    [[nodiscard]] std::string pointer(std::string_view key) const;
    /// The JSON pointer of the object itself.
    [[nodiscard]] std::string pointer() const;
    /// "file: pointer/key: what" as an InvalidInput error.
    [[nodiscard]] Error fail(std::string_view key, std::string_view what) const;
    /// "file: pointer: what" for the object itself.
    [[nodiscard]] Error fail_here(std::string_view what) const;

    /// Reads an integer in [lo, hi] into `out` when the key is present (2.0 counts as 2; 2.7,
    /// strings and out-of-range values are errors). Returns whether the key was present.
    template <class T>
        requires std::is_integral_v<T> && (!std::is_same_v<T, bool>)
    Result<bool> read(std::string_view key, T& out, std::int64_t lo, std::int64_t hi) {
        auto v = integer(key, lo, hi);
        if (!v) {
            return v.error();
        }
        if (*v) {
            out = static_cast<T>(**v);
        }
        return v->has_value();
    }
    /// Reads a finite number in `range` into `out` when present.
    template <class T>
        requires std::is_floating_point_v<T>
    Result<bool> read(std::string_view key, T& out, const Range& range) {
        auto v = number(key, range);
        if (!v) {
            return v.error();
        }
        if (*v) {
            out = static_cast<T>(**v);
        }
        return v->has_value();
    }
    /// Reads true/false when present.
    Result<bool> read(std::string_view key, bool& out);
    /// Reads a string when present.
    Result<bool> read(std::string_view key, std::string& out);
    /// Reads [x, y, z] with every component in `range` when present.
    Result<bool> read(std::string_view key, glm::vec3& out, const Range& range);
    /// Reads one of `names` (out becomes its index) when present.
    Result<bool> read_choice(std::string_view key, std::span<const std::string_view> names,
                             std::size_t& out);

    /// The integer at `key`, nullopt when absent.
    Result<std::optional<std::int64_t>> integer(std::string_view key, std::int64_t lo,
                                                std::int64_t hi);
    /// The finite number at `key`, nullopt when absent.
    Result<std::optional<double>> number(std::string_view key, const Range& range);
    /// An array of 1..max_size elements at `key` (nullopt when absent).
    Result<std::optional<std::size_t>> array(std::string_view key, std::size_t min_size,
                                             std::size_t max_size);
    /// A reader for the object at `key` (nullopt when absent; an error when not an object).
    Result<std::optional<JsonReader>> object(std::string_view key);
    /// A reader for element `index` of the array at `key` (which the caller checked).
    [[nodiscard]] JsonReader element(std::string_view key, std::size_t index) const;
    /// Reads element `index` of the array at `key` as a number in `range`.
    Result<double> element_number(std::string_view key, std::size_t index, const Range& range);
    /// Reads element `index` of the array at `key` as [x, y, z] in `range`.
    Result<glm::vec3> element_vec3(std::string_view key, std::size_t index, const Range& range);

    /// Marks keys as read without reading them (keys that belong to the container).
    void accept(std::initializer_list<std::string_view> keys);
    /// Keys present but never read.
    [[nodiscard]] std::vector<std::string> unread() const;
    /// Adds "file: pointer/key: unknown key, ignored" (with `hint` when not empty) for every
    /// unread key to the warnings (the log when the reader has none); returns how many.
    std::size_t warn_unread(std::string_view hint = {});

  private:
    JsonReader(const nlohmann::json& value, const JsonReader& parent, std::string rel);
    Result<glm::vec3> vec3_of(const nlohmann::json& v, const std::string& at,
                              const Range& range) const;

    const nlohmann::json* m_json;
    std::string m_file;
    std::string m_base; // absolute pointer of the root object
    std::string m_rel;  // pointer of this object inside the root ("" for the root)
    std::vector<std::string>* m_warnings;
    std::shared_ptr<const Origins> m_origins;
    std::shared_ptr<std::set<std::string, std::less<>>> m_read;
};

} // namespace ink
