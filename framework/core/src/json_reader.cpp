#include <ink/core/json_reader.hpp>
#include <ink/core/log.hpp>

#include <fmt/format.h>

#include <cmath>

namespace ink {

using nlohmann::json;

std::string format_number(double v) {
    if (std::isnan(v)) {
        return "nan";
    }
    if (std::isinf(v)) {
        return v > 0 ? "inf" : "-inf";
    }
    return fmt::format("{}", v);
}

std::string Range::str() const {
    return fmt::format("{}{}, {}{}", open_lo ? "(" : "[", format_number(lo), format_number(hi),
                       open_hi ? ")" : "]");
}

std::string quote_json(const json& v) {
    std::string s = v.dump();
    if (s.size() > 40) {
        s = s.substr(0, 37) + "...";
    }
    return s;
}

JsonReader::JsonReader(const json& object, std::string file, std::string pointer,
                       std::vector<std::string>* warnings)
    : m_json(&object), m_file(std::move(file)), m_base(std::move(pointer)), m_warnings(warnings),
      m_read(std::make_shared<std::set<std::string, std::less<>>>()) {}

JsonReader::JsonReader(const json& value, const JsonReader& parent, std::string rel)
    : m_json(&value), m_file(parent.m_file), m_base(parent.m_base), m_rel(std::move(rel)),
      m_warnings(parent.m_warnings), m_origins(parent.m_origins),
      m_read(std::make_shared<std::set<std::string, std::less<>>>()) {}

Result<void> JsonReader::expect_object() const {
    if (!m_json->is_object()) {
        return fail_here("must be an object, got " + quote_json(*m_json));
    }
    return {};
}

bool JsonReader::has(std::string_view key) const {
    return m_json->is_object() && m_json->contains(key);
}

const json* JsonReader::find(std::string_view key) {
    if (!has(key)) {
        return nullptr;
    }
    m_read->emplace(key);
    return &(*m_json)[std::string(key)];
}

std::string JsonReader::pointer() const {
    if (m_origins) {
        // The longest prefix of this object's own pointer that an origin names.
        for (std::string rel = m_rel; !rel.empty(); rel = rel.substr(0, rel.rfind('/'))) {
            if (auto it = m_origins->find(rel); it != m_origins->end()) {
                return it->second + m_rel;
            }
        }
    }
    return m_base + m_rel;
}

std::string JsonReader::pointer(std::string_view key) const {
    const std::string rel = m_rel + "/" + std::string(key);
    if (m_origins) {
        for (std::string r = rel; !r.empty(); r = r.substr(0, r.rfind('/'))) {
            if (auto it = m_origins->find(r); it != m_origins->end()) {
                return it->second + rel;
            }
        }
    }
    return m_base + rel;
}

Error JsonReader::fail(std::string_view key, std::string_view what) const {
    return error(ErrorKind::InvalidInput, fmt::format("{}: {}: {}", m_file, pointer(key), what));
}

Error JsonReader::fail_here(std::string_view what) const {
    const std::string at = pointer();
    return error(ErrorKind::InvalidInput,
                 fmt::format("{}: {}: {}", m_file, at.empty() ? "/" : at, what));
}

Result<std::optional<std::int64_t>> JsonReader::integer(std::string_view key, std::int64_t lo,
                                                        std::int64_t hi) {
    const json* v = find(key);
    if (v == nullptr) {
        return std::optional<std::int64_t>{};
    }
    const bool numeric = v->is_number();
    const double d = numeric ? v->get<double>() : 0.0;
    if (!numeric || !std::isfinite(d) || d != std::floor(d) || d < static_cast<double>(lo) ||
        d > static_cast<double>(hi)) {
        return fail(
            key, fmt::format("must be an integer from {} to {}, got {}", lo, hi, quote_json(*v)));
    }
    return std::optional<std::int64_t>{static_cast<std::int64_t>(d)};
}

Result<std::optional<double>> JsonReader::number(std::string_view key, const Range& range) {
    const json* v = find(key);
    if (v == nullptr) {
        return std::optional<double>{};
    }
    const bool numeric = v->is_number() && std::isfinite(v->get<double>());
    if (!numeric || !range.contains(v->get<double>())) {
        return fail(key,
                    fmt::format("must be a number in {}, got {}", range.str(), quote_json(*v)));
    }
    return std::optional<double>{v->get<double>()};
}

Result<bool> JsonReader::read(std::string_view key, bool& out) {
    const json* v = find(key);
    if (v == nullptr) {
        return false;
    }
    if (!v->is_boolean()) {
        return fail(key, "must be true or false, got " + quote_json(*v));
    }
    out = v->get<bool>();
    return true;
}

Result<bool> JsonReader::read(std::string_view key, std::string& out) {
    const json* v = find(key);
    if (v == nullptr) {
        return false;
    }
    if (!v->is_string()) {
        return fail(key, "must be a string, got " + quote_json(*v));
    }
    out = v->get<std::string>();
    return true;
}

Result<glm::vec3> JsonReader::vec3_of(const json& v, const std::string& at,
                                      const Range& range) const {
    const auto bad = [&] {
        return error(ErrorKind::InvalidInput,
                     fmt::format("{}: {}: must be [x, y, z] with numbers in {}, got {}", m_file, at,
                                 range.str(), quote_json(v)));
    };
    if (!v.is_array() || v.size() != 3) {
        return bad();
    }
    glm::vec3 out(0.0f);
    for (std::size_t i = 0; i < 3; ++i) {
        if (!v[i].is_number() || !std::isfinite(v[i].get<double>()) ||
            !range.contains(v[i].get<double>())) {
            return bad();
        }
        out[static_cast<int>(i)] = v[i].get<float>();
    }
    return out;
}

Result<bool> JsonReader::read(std::string_view key, glm::vec3& out, const Range& range) {
    const json* v = find(key);
    if (v == nullptr) {
        return false;
    }
    auto c = vec3_of(*v, pointer(key), range);
    if (!c) {
        return c.error();
    }
    out = *c;
    return true;
}

Result<bool> JsonReader::read_choice(std::string_view key, std::span<const std::string_view> names,
                                     std::size_t& out) {
    const json* v = find(key);
    if (v == nullptr) {
        return false;
    }
    std::string list;
    for (std::string_view n : names) {
        list += (list.empty() ? "" : ", ") + std::string(n);
    }
    if (!v->is_string()) {
        return fail(key, fmt::format("must be one of {}, got {}", list, quote_json(*v)));
    }
    const std::string s = v->get<std::string>();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == s) {
            out = i;
            return true;
        }
    }
    return fail(key, fmt::format("must be one of {}, got {}", list, quote_json(*v)));
}

Result<std::optional<std::size_t>> JsonReader::array(std::string_view key, std::size_t min_size,
                                                     std::size_t max_size) {
    const json* v = find(key);
    if (v == nullptr) {
        return std::optional<std::size_t>{};
    }
    if (!v->is_array() || v->size() < min_size || v->size() > max_size) {
        const std::string count = min_size == max_size
                                      ? std::to_string(min_size)
                                      : fmt::format("{} to {}", min_size, max_size);
        return fail(key,
                    fmt::format("must be an array of {} elements, got {}", count, quote_json(*v)));
    }
    return std::optional<std::size_t>{v->size()};
}

Result<std::optional<JsonReader>> JsonReader::object(std::string_view key) {
    const json* v = find(key);
    if (v == nullptr) {
        return std::optional<JsonReader>{};
    }
    if (!v->is_object()) {
        return fail(key, "must be an object, got " + quote_json(*v));
    }
    return std::optional<JsonReader>{JsonReader(*v, *this, m_rel + "/" + std::string(key))};
}

JsonReader JsonReader::element(std::string_view key, std::size_t index) const {
    const json& arr = (*m_json)[std::string(key)];
    return JsonReader(arr[index], *this,
                      m_rel + "/" + std::string(key) + "/" + std::to_string(index));
}

Result<double> JsonReader::element_number(std::string_view key, std::size_t index,
                                          const Range& range) {
    const json& v = (*m_json)[std::string(key)][index];
    if (!v.is_number() || !std::isfinite(v.get<double>()) || !range.contains(v.get<double>())) {
        return fail(std::string(key) + "/" + std::to_string(index),
                    fmt::format("must be a number in {}, got {}", range.str(), quote_json(v)));
    }
    return v.get<double>();
}

Result<glm::vec3> JsonReader::element_vec3(std::string_view key, std::size_t index,
                                           const Range& range) {
    const json& v = (*m_json)[std::string(key)][index];
    return vec3_of(v, pointer(std::string(key) + "/" + std::to_string(index)), range);
}

void JsonReader::accept(std::initializer_list<std::string_view> keys) {
    for (std::string_view k : keys) {
        m_read->emplace(k);
    }
}

std::vector<std::string> JsonReader::unread() const {
    std::vector<std::string> out;
    if (!m_json->is_object()) {
        return out;
    }
    for (auto it = m_json->begin(); it != m_json->end(); ++it) {
        if (m_read->find(it.key()) == m_read->end()) {
            out.push_back(it.key());
        }
    }
    return out;
}

std::size_t JsonReader::warn_unread(std::string_view hint) {
    const std::vector<std::string> keys = unread();
    for (const std::string& key : keys) {
        std::string w = fmt::format("{}: {}: unknown key, ignored", m_file, pointer(key));
        if (!hint.empty()) {
            w += fmt::format(" ({})", hint);
        }
        if (m_warnings != nullptr) {
            m_warnings->push_back(std::move(w));
        } else {
            log::warn("json", "{}", w);
        }
        m_read->insert(key); // once
    }
    return keys.size();
}

} // namespace ink
