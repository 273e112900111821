#pragma once
// The test corpora and the acceptance rules for them, shared by the loader's corpus test
// (tests/framework/assets) and inkwell-render's (tests/tools/render): where the corpora are,
// which Khronos glTF-Validator files must be refused (exit code 2) and which must load.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace ink::test {

namespace corpus_fs = std::filesystem;

/// ../shared/corpus beside the repository, or $INK_CORPUS_DIR.
inline corpus_fs::path corpus_dir() {
    if (const char* env = std::getenv("INK_CORPUS_DIR")) {
        return env;
    }
    return corpus_fs::path(INK_SOURCE_DIR) / ".." / "shared" / "corpus";
}

/// Debian's assimp-testmodels glTF 2 folder.
inline corpus_fs::path assimp_gltf_dir() {
    return "/usr/share/assimp/models/glTF2";
}

/// A whole file as bytes ("" when unreadable).
inline std::string read_file(const corpus_fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

/// Every .gltf / .glb under root, sorted.
inline std::vector<corpus_fs::path> gltf_files(const corpus_fs::path& root) {
    std::vector<corpus_fs::path> files;
    for (const auto& entry : corpus_fs::recursive_directory_iterator(root)) {
        const std::string ext = entry.path().extension().string();
        if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb")) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

/// The asset's JSON (the GLB JSON chunk for .glb), and whether it has a BIN chunk.
inline nlohmann::json asset_json(const corpus_fs::path& path, bool& has_bin) {
    const std::string bytes = read_file(path);
    has_bin = false;
    if (bytes.size() >= 20 && bytes.compare(0, 4, "glTF") == 0) {
        std::uint32_t length = 0;
        std::memcpy(&length, bytes.data() + 12, 4);
        if (20ull + length > bytes.size()) {
            return nlohmann::json();
        }
        has_bin = bytes.size() >= 20ull + length + 8 &&
                  bytes.compare(20 + length + 4, 4, "BIN\0", 4) == 0;
        return nlohmann::json::parse(bytes.substr(20, length), nullptr, false);
    }
    return nlohmann::json::parse(bytes, nullptr, false);
}

/// The extensions Inkwell honours (docs/assets.md); a test in validation_test.cpp checks that the
/// loader accepts a file requiring each of them.
inline constexpr std::array<std::string_view, 6> SUPPORTED_EXTENSIONS = {
    "KHR_lights_punctual",
    "KHR_materials_unlit",
    "KHR_texture_transform",
    "KHR_materials_emissive_strength",
    "KHR_materials_pbrSpecularGlossiness",
    "KHR_mesh_quantization"};

/// Whether some bufferView of `doc` reads buffer `index`.
inline bool buffer_in_use(const nlohmann::json& doc, std::size_t index) {
    for (const nlohmann::json& view : doc.value("bufferViews", nlohmann::json::array())) {
        if (view.is_object() && view.value("buffer", -1) == static_cast<long long>(index)) {
            return true;
        }
    }
    return false;
}

/// Zero-error validator files must load when they require only supported extensions and every
/// buffer a bufferView reads has bytes (a data: URI, a file beside it, or the GLB chunk).
inline bool must_load(const corpus_fs::path& asset) {
    bool has_bin = false;
    const nlohmann::json doc = asset_json(asset, has_bin);
    if (!doc.is_object()) {
        return false;
    }
    for (const nlohmann::json& name : doc.value("extensionsRequired", nlohmann::json::array())) {
        if (!name.is_string() || std::find(SUPPORTED_EXTENSIONS.begin(), SUPPORTED_EXTENSIONS.end(),
                                           name.get<std::string>()) == SUPPORTED_EXTENSIONS.end()) {
            return false;
        }
    }
    const bool glb = asset.extension() == ".glb";
    const nlohmann::json buffers = doc.value("buffers", nlohmann::json::array());
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const nlohmann::json& buffer = buffers[i];
        if (!buffer.is_object()) {
            return false;
        }
        if (!buffer.contains("uri")) {
            const bool placeholder = glb && i != 0 && !buffer_in_use(doc, i);
            if (!placeholder && (!glb || i != 0 || !has_bin)) {
                return false;
            }
        } else if (!buffer["uri"].is_string()) {
            return false;
        } else {
            const std::string uri = buffer["uri"];
            if (!uri.starts_with("data:") &&
                !corpus_fs::is_regular_file(asset.parent_path() / uri)) {
                return false;
            }
        }
    }
    return true;
}

/// The validator codes whose files the issue says must be refused (exit code 2).
inline bool must_be_refused(const std::string& code) {
    static constexpr std::array<std::string_view, 15> LISTED = {
        "INVALID_JSON",
        "ACCESSOR_INDEX_OOB",
        "ACCESSOR_TOO_LONG",
        "ACCESSOR_SMALL_BYTESTRIDE",
        "ACCESSOR_SPARSE_COUNT_OUT_OF_RANGE",
        "BUFFER_VIEW_TOO_LONG",
        "BUFFER_VIEW_INVALID_BYTE_STRIDE",
        "BUFFER_VIEW_TOO_BIG_BYTE_STRIDE",
        "BUFFER_BYTE_LENGTH_MISMATCH",
        "NODE_LOOP",
        "MESH_PRIMITIVE_INDICES_ACCESSOR_INVALID_FORMAT",
        "MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT",
        "MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT",
        "UNKNOWN_ASSET_MAJOR_VERSION",
        "GLB_", // any GLB_* code
    };
    for (std::string_view listed : LISTED) {
        if (listed == "GLB_" ? code.starts_with(listed) : code == listed) {
            return true;
        }
    }
    return false;
}

/// What the acceptance rules expect of one validator file.
enum class Expectation { Refuse, Load, Either };

/// The expectation for a validator asset from its X.gltf.report.json (Either when it has no
/// readable report). `codes` receives the error codes, space-separated.
inline Expectation validator_expectation(const corpus_fs::path& asset, std::string* codes = nullptr,
                                         int* errors = nullptr) {
    const nlohmann::json report =
        nlohmann::json::parse(read_file(asset.string() + ".report.json"), nullptr, false);
    if (!report.is_object() || !report.contains("issues")) {
        return Expectation::Either;
    }
    const int count = report["issues"].value("numErrors", 0);
    if (errors != nullptr) {
        *errors = count;
    }
    bool refuse = false;
    for (const nlohmann::json& m : report["issues"].value("messages", nlohmann::json::array())) {
        if (m.value("severity", -1) == 0) {
            const std::string code = m.value("code", "");
            if (codes != nullptr) {
                *codes += code + " ";
            }
            refuse = refuse || must_be_refused(code);
        }
    }
    if (refuse) {
        return Expectation::Refuse;
    }
    return count == 0 && must_load(asset) ? Expectation::Load : Expectation::Either;
}

} // namespace ink::test
