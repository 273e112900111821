#include "accessor_reader.hpp"
#include "validate.hpp"

#include <string>

namespace ink::assets::detail {
namespace {

constexpr int TARGET_ELEMENT_ARRAY = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;

std::string num(std::uint64_t v) {
    return std::to_string(v);
}

void validate_buffer_views(const tinygltf::Model& model, Diagnostics& diag) {
    for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
        const tinygltf::BufferView& view = model.bufferViews[i];
        const std::string path = json_path("bufferViews", i);
        if (!valid_index(view.buffer, model.buffers.size())) {
            diag.error(path + "/buffer",
                       "buffer " + std::to_string(view.buffer) + " does not exist");
            continue;
        }
        const std::uint64_t length =
            model.buffers[static_cast<std::size_t>(view.buffer)].data.size();
        if (view.byteLength < 1) {
            diag.error(path + "/byteLength", "must be at least 1");
        } else if (view.byteOffset > length || view.byteLength > length - view.byteOffset) {
            diag.error(path, "byteOffset " + num(view.byteOffset) + " + byteLength " +
                                 num(view.byteLength) + " exceeds buffer " +
                                 std::to_string(view.buffer) + " (length " + num(length) + ")");
        }
        if (view.byteStride != 0) {
            if (view.byteStride < 4 || view.byteStride > 252 || view.byteStride % 4 != 0) {
                diag.error(path + "/byteStride", "must be a multiple of 4 in 4..252");
            } else if (view.byteStride > view.byteLength) {
                diag.error(path + "/byteStride", "byteStride " + num(view.byteStride) +
                                                     " exceeds byteLength " + num(view.byteLength));
            }
            // tinygltf marks views used for indices as element arrays: those must be packed.
            if (view.target == TARGET_ELEMENT_ARRAY) {
                diag.error(path + "/byteStride", "not allowed on an index (element array) view");
            }
        }
    }
}

bool allowed_component_type(int type) {
    return component_size(type) != 0;
}

void validate_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a,
                     const std::string& path, Diagnostics& diag) {
    const std::string sparse = path + "/sparse";
    if (a.sparse.count < 1 || static_cast<std::uint64_t>(a.sparse.count) > a.count) {
        diag.error(sparse + "/count", "count " + std::to_string(a.sparse.count) +
                                          " outside 1..accessor count " + num(a.count));
        return;
    }
    const auto count = static_cast<std::uint64_t>(a.sparse.count);
    const int itype = a.sparse.indices.componentType;
    if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
        diag.error(sparse + "/indices/componentType", "must be an unsigned integer type");
        return;
    }
    struct Part {
        const char* name;
        int view;
        int offset;
        std::uint64_t bytes;
    };
    const Part parts[] = {
        {"indices", a.sparse.indices.bufferView, a.sparse.indices.byteOffset,
         count * component_size(itype)},
        {"values", a.sparse.values.bufferView, a.sparse.values.byteOffset,
         count * element_size(a.type, a.componentType)},
    };
    for (const Part& part : parts) {
        const std::string where = sparse + "/" + part.name;
        if (!valid_index(part.view, model.bufferViews.size())) {
            diag.error(where + "/bufferView",
                       "bufferView " + std::to_string(part.view) + " does not exist");
            return;
        }
        const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(part.view)];
        if (view.byteStride != 0) {
            diag.error(where + "/bufferView", "a sparse bufferView must not have byteStride");
        }
        if (part.offset < 0 || static_cast<std::uint64_t>(part.offset) > view.byteLength ||
            part.bytes > view.byteLength - static_cast<std::uint64_t>(part.offset)) {
            diag.error(where, "count " + num(count) + " needs " + num(part.bytes) +
                                  " bytes, past the end of bufferView " +
                                  std::to_string(part.view) + " (length " + num(view.byteLength) +
                                  ")");
            return;
        }
    }
    if (diag.failed()) {
        return; // the view ranges themselves may be bad
    }
    Result<std::vector<std::uint32_t>> indices = read_sparse_indices(model, a);
    if (!indices) {
        diag.error(sparse + "/indices", indices.error().message);
        return;
    }
    for (std::size_t i = 0; i < indices->size(); ++i) {
        if ((*indices)[i] >= a.count) {
            diag.error(sparse + "/indices", "index " + num((*indices)[i]) + " at " + num(i) +
                                                " is not below the accessor count " + num(a.count));
            return;
        }
        if (i > 0 && (*indices)[i] <= (*indices)[i - 1]) {
            diag.error(sparse + "/indices", "indices must strictly increase (at " + num(i) + ")");
            return;
        }
    }
}

void validate_accessor(const tinygltf::Model& model, std::size_t i, const LoadOptions& options,
                       Diagnostics& diag) {
    const tinygltf::Accessor& a = model.accessors[i];
    const std::string path = json_path("accessors", i);
    if (!allowed_component_type(a.componentType)) {
        diag.error(path + "/componentType",
                   std::to_string(a.componentType) + " is not a glTF 2.0 component type");
        return;
    }
    if (a.count < 1) {
        diag.error(path + "/count", "must be at least 1");
        return;
    }
    if (a.normalized && (a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                         a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
        diag.error(path + "/normalized", "only byte and short components may be normalized");
    }
    const std::uint64_t elem = element_size(a.type, a.componentType);
    if (a.bufferView < 0) {
        // Zeros (plus sparse values) that we would have to allocate.
        if (a.count > options.max_buffer_bytes / elem) {
            diag.error(path + "/count",
                       "count " + num(a.count) + " without a bufferView is over the buffer limit");
            return;
        }
    } else if (!valid_index(a.bufferView, model.bufferViews.size())) {
        diag.error(path + "/bufferView",
                   "bufferView " + std::to_string(a.bufferView) + " does not exist");
        return;
    } else {
        const tinygltf::BufferView& view =
            model.bufferViews[static_cast<std::size_t>(a.bufferView)];
        const std::uint64_t stride = view.byteStride != 0 ? view.byteStride : elem;
        if (view.byteStride != 0 && view.byteStride < elem) {
            diag.error(path, "element of " + num(elem) + " bytes is larger than byteStride " +
                                 num(view.byteStride) + " of bufferView " +
                                 std::to_string(a.bufferView));
            return;
        }
        if (a.byteOffset % component_size(a.componentType) != 0 ||
            (view.byteOffset + a.byteOffset) % component_size(a.componentType) != 0) {
            diag.warn(path + "/byteOffset", "not aligned to the component size");
        }
        // byteOffset + (count - 1) * stride + last element <= byteLength, without overflow.
        const std::uint64_t length = view.byteLength;
        const std::uint64_t span = element_span(a.type, a.componentType);
        const bool fits = a.byteOffset <= length && span <= length - a.byteOffset &&
                          (a.count - 1) <= (length - a.byteOffset - span) / stride;
        if (!fits) {
            diag.error(path, "count " + num(a.count) + " × stride " + num(stride) +
                                 (a.byteOffset != 0 ? " at byteOffset " + num(a.byteOffset) : "") +
                                 " exceeds bufferView " + std::to_string(a.bufferView) +
                                 " (length " + num(length) + ")");
            return;
        }
    }
    if (a.sparse.isSparse) {
        validate_sparse(model, a, path, diag);
    }
}

} // namespace

void validate_buffers(const tinygltf::Model& model, const JsonPrepass& prepass,
                      const LoadOptions& options, Diagnostics& diag) {
    for (std::size_t i = 0; i < model.buffers.size(); ++i) {
        if (model.buffers[i].data.size() > options.max_buffer_bytes) {
            diag.error(json_path("buffers", i), "over the buffer size limit");
        }
    }
    validate_buffer_views(model, diag);
    if (diag.failed()) {
        return; // accessor checks assume sane views
    }
    for (std::size_t i = 0; i < model.accessors.size(); ++i) {
        if (prepass.unknown_type_accessors.contains(static_cast<int>(i))) {
            continue; // refused only if something uses it (validate_meshes)
        }
        validate_accessor(model, i, options, diag);
    }
}

} // namespace ink::assets::detail
