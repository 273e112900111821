#include "inkwell_extras.hpp"

#include <cmath>

namespace ink::assets::detail {

nlohmann::json to_json(const tinygltf::Value& value) {
    switch (value.Type()) {
    case tinygltf::NULL_TYPE:
        return nullptr;
    case tinygltf::BOOL_TYPE:
        return value.Get<bool>();
    case tinygltf::INT_TYPE:
        return value.Get<int>();
    case tinygltf::REAL_TYPE:
        return value.Get<double>();
    case tinygltf::STRING_TYPE:
        return value.Get<std::string>();
    case tinygltf::ARRAY_TYPE: {
        nlohmann::json out = nlohmann::json::array();
        for (std::size_t i = 0; i < value.ArrayLen(); ++i) {
            out.push_back(to_json(value.Get(static_cast<int>(i))));
        }
        return out;
    }
    case tinygltf::OBJECT_TYPE: {
        nlohmann::json out = nlohmann::json::object();
        for (const std::string& key : value.Keys()) {
            out[key] = to_json(value.Get(key));
        }
        return out;
    }
    case tinygltf::BINARY_TYPE:
        break;
    }
    return nullptr;
}

void merge_inkwell_extras(const tinygltf::Value& extras, const std::string& extras_path, Node& node,
                          Diagnostics& diag) {
    if (!extras.IsObject() || !extras.Has("inkwell")) {
        return; // other extras (Blender's own custom properties) are not ours
    }
    const std::string path = extras_path + "/inkwell";
    const nlohmann::json own = to_json(extras.Get("inkwell"));
    if (!own.is_object()) {
        diag.error(path, "must be an object");
        return;
    }
    auto origins = node.inkwell_origins
                       ? std::make_shared<JsonReader::Origins>(*node.inkwell_origins)
                       : std::make_shared<JsonReader::Origins>();
    if (!node.inkwell.is_object()) {
        node.inkwell = nlohmann::json::object();
    }
    // Forgets where the keys under `prefix` came from (they are replaced as a whole).
    const auto forget = [&](const std::string& prefix) {
        for (auto it = origins->lower_bound(prefix + "/");
             it != origins->end() && it->first.rfind(prefix + "/", 0) == 0;) {
            it = origins->erase(it);
        }
    };
    for (auto it = own.begin(); it != own.end(); ++it) {
        const std::string key = "/" + it.key();
        nlohmann::json& slot = node.inkwell[it.key()];
        if (it.key() == "outline" && it->is_object() && slot.is_object()) {
            for (auto sub = it->begin(); sub != it->end(); ++sub) {
                slot[sub.key()] = *sub;
                (*origins)[key + "/" + sub.key()] = path;
                forget(key + "/" + sub.key());
            }
            continue;
        }
        slot = *it;
        (*origins)[key] = path;
        forget(key);
    }
    node.inkwell_origins = std::move(origins);
}

} // namespace ink::assets::detail
