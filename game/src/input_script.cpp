#include "input_script.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace ink::game {
namespace {

constexpr std::array<std::string_view, SCRIPT_KEY_COUNT> KEY_NAMES = {
    "W", "A", "S", "D", "Space", "Shift", "0",    "1",    "2",     "3",  "4",
    "5", "6", "O", "H", "F1",    "Up",    "Down", "Left", "Right", "Tab"};

bool same_ignoring_case(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])) != 0) {
            ++i;
        }
        const std::size_t start = i;
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])) == 0) {
            ++i;
        }
        if (i > start) {
            out.push_back(line.substr(start, i - start));
        }
    }
    return out;
}

// A finite number, the whole word.
std::optional<double> number(std::string_view word) {
    double value = 0.0;
    const char* end = word.data() + word.size();
    const auto [ptr, ec] = std::from_chars(word.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

} // namespace

std::string_view script_key_name(ScriptKey key) {
    return KEY_NAMES[static_cast<std::size_t>(key)];
}

Result<std::vector<ScriptEvent>> parse_input_script(std::string_view text,
                                                    const std::string& name) {
    std::vector<ScriptEvent> events;
    int line_number = 0;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        std::string_view line = text.substr(begin, end - begin);
        begin = end + 1;
        ++line_number;
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
            line = line.substr(0, hash);
        }
        const std::vector<std::string_view> w = words(line);
        if (w.empty()) {
            if (end == text.size()) {
                break;
            }
            continue;
        }
        const std::string at = name + ":" + std::to_string(line_number) + ": ";
        auto fail = [&](const std::string& what) {
            return error(ErrorKind::InvalidInput, at + what);
        };
        ScriptEvent e;
        e.line = line_number;
        const std::optional<double> time = number(w[0]);
        if (!time || *time < 0.0) {
            return fail("'" + std::string(w[0]) + "' is not a time in seconds (a number >= 0)");
        }
        e.time = *time;
        if (!events.empty() && e.time < events.back().time) {
            return fail("time " + std::string(w[0]) + " is before the previous event's");
        }
        if (w.size() < 2) {
            return fail("missing action after the time");
        }
        const std::string_view action = w[1];
        std::size_t args = 0;
        if (action == "press" || action == "release") {
            e.action = action == "press" ? ScriptAction::Press : ScriptAction::Release;
            args = 1;
            if (w.size() < 3) {
                return fail(std::string(action) +
                            " needs a key (W A S D Space Shift 0-6 O H F1 Up Down Left Right Tab)");
            }
            const auto it =
                std::find_if(KEY_NAMES.begin(), KEY_NAMES.end(),
                             [&](std::string_view k) { return same_ignoring_case(k, w[2]); });
            if (it == KEY_NAMES.end()) {
                return fail("unknown key '" + std::string(w[2]) +
                            "' (expected W, A, S, D, Space, Shift, 0-6, O, H, F1, Up, Down, Left, "
                            "Right or Tab)");
            }
            e.key = static_cast<ScriptKey>(it - KEY_NAMES.begin());
        } else if (action == "look" || action == "resize") {
            const bool look = action == "look";
            e.action = look ? ScriptAction::Look : ScriptAction::Resize;
            args = 2;
            if (w.size() < 4) {
                return fail(look ? "look needs DYAW DPITCH (degrees)"
                                 : "resize needs W H (pixels)");
            }
            const std::optional<double> a = number(w[2]);
            const std::optional<double> b = number(w[3]);
            if (look && (!a || !b || std::abs(*a) > 1e6 || std::abs(*b) > 1e6)) {
                return fail("look needs two numbers of degrees, got '" + std::string(w[2]) + " " +
                            std::string(w[3]) + "'");
            }
            if (!look && (!a || !b || *a != std::floor(*a) || *b != std::floor(*b) || *a < 1 ||
                          *b < 1 || *a > 16384 || *b > 16384)) {
                return fail("resize needs two whole numbers of pixels in 1..16384, got '" +
                            std::string(w[2]) + " " + std::string(w[3]) + "'");
            }
            e.a = static_cast<float>(*a);
            e.b = static_cast<float>(*b);
        } else if (action == "quit") {
            e.action = ScriptAction::Quit;
        } else if (action == "minimize") {
            e.action = ScriptAction::Minimize;
        } else if (action == "restore") {
            e.action = ScriptAction::Restore;
        } else {
            return fail("unknown action '" + std::string(action) +
                        "' (expected press, release, look, quit, resize, minimize or restore)");
        }
        if (w.size() > 2 + args) {
            return fail("unexpected '" + std::string(w[2 + args]) + "' after " +
                        std::string(action));
        }
        events.push_back(e);
        if (end == text.size()) {
            break;
        }
    }
    return events;
}

Result<std::vector<ScriptEvent>> load_input_script(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    if (!in || std::filesystem::is_directory(path, ec)) {
        return error(ErrorKind::NotFound, path.string() + ": cannot read the input script");
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        return error(ErrorKind::NotFound, path.string() + ": cannot read the input script");
    }
    return parse_input_script(text.str(), path.filename().string());
}

} // namespace ink::game
