#include "accessor_reader.hpp"

#include <algorithm>
#include <cstring>

namespace ink::assets::detail {
namespace {

// A validated byte range inside a buffer: [data, data + size).
struct Range {
    const unsigned char* data = nullptr;
    std::size_t size = 0;
};

Result<Range> view_range(const tinygltf::Model& model, int buffer_view, std::size_t offset) {
    if (buffer_view < 0 || static_cast<std::size_t>(buffer_view) >= model.bufferViews.size()) {
        return ink::error(ErrorKind::Internal, "bufferView index out of range");
    }
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(buffer_view)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
        return ink::error(ErrorKind::Internal, "buffer index out of range");
    }
    const auto& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset ||
        offset > view.byteLength) {
        return ink::error(ErrorKind::Internal, "bufferView range outside its buffer");
    }
    return Range{data.data() + view.byteOffset + offset, view.byteLength - offset};
}

// Whether `count` elements of `elem` bytes at `stride` fit in `size` bytes.
bool fits(std::size_t count, std::size_t stride, std::size_t elem, std::size_t size) {
    if (count == 0) {
        return true;
    }
    if (elem > size || stride == 0) {
        return false;
    }
    return (count - 1) <= (size - elem) / stride;
}

// A T from unaligned bytes (host order: glTF is little-endian, as the hosts we build for).
template <class T>
T load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// A normalized signed integer maps to [-1, 1]; the most negative value clamps to -1.
float snorm(float v, float max, bool normalized) {
    return normalized ? std::max(v / max, -1.0f) : v;
}

float read_component(const unsigned char* p, int component_type, bool normalized) {
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return snorm(load<std::int8_t>(p), 127.0f, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? load<std::uint8_t>(p) / 255.0f : load<std::uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return snorm(load<std::int16_t>(p), 32767.0f, normalized);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return normalized ? load<std::uint16_t>(p) / 65535.0f : load<std::uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return static_cast<float>(load<std::uint32_t>(p));
    default:
        return load<float>(p);
    }
}

std::uint32_t read_uint(const unsigned char* p, int component_type) {
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return load<std::uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return load<std::uint16_t>(p);
    default:
        return load<std::uint32_t>(p);
    }
}

} // namespace

std::size_t component_size(int component_type) {
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

std::size_t component_count(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return 1;
    case TINYGLTF_TYPE_VEC2:
        return 2;
    case TINYGLTF_TYPE_VEC3:
        return 3;
    case TINYGLTF_TYPE_VEC4:
    case TINYGLTF_TYPE_MAT2:
        return 4;
    case TINYGLTF_TYPE_MAT3:
        return 9;
    case TINYGLTF_TYPE_MAT4:
        return 16;
    default:
        return 0;
    }
}

std::size_t element_size(int type, int component_type) {
    const std::size_t size = component_size(component_type);
    // Matrix columns start on 4-byte boundaries (glTF 2.0, 3.6.2.4).
    if (type == TINYGLTF_TYPE_MAT2 && size == 1) {
        return 8;
    }
    if (type == TINYGLTF_TYPE_MAT3 && size == 1) {
        return 12;
    }
    if (type == TINYGLTF_TYPE_MAT3 && size == 2) {
        return 24;
    }
    return size * component_count(type);
}

std::size_t element_span(int type, int component_type) {
    const std::size_t size = component_size(component_type);
    const std::size_t padded = element_size(type, component_type);
    if (type == TINYGLTF_TYPE_MAT2 && size == 1) {
        return padded - 2;
    }
    if (type == TINYGLTF_TYPE_MAT3 && size <= 2) {
        return padded - (4 - 3 * size % 4) % 4;
    }
    return padded;
}

std::string format_name(int type, int component_type, bool normalized) {
    std::string name;
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        name = "SCALAR";
        break;
    case TINYGLTF_TYPE_VEC2:
        name = "VEC2";
        break;
    case TINYGLTF_TYPE_VEC3:
        name = "VEC3";
        break;
    case TINYGLTF_TYPE_VEC4:
        name = "VEC4";
        break;
    case TINYGLTF_TYPE_MAT2:
        name = "MAT2";
        break;
    case TINYGLTF_TYPE_MAT3:
        name = "MAT3";
        break;
    case TINYGLTF_TYPE_MAT4:
        name = "MAT4";
        break;
    default:
        name = "type " + std::to_string(type);
        break;
    }
    switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        name += " BYTE";
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        name += " UNSIGNED_BYTE";
        break;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        name += " SHORT";
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        name += " UNSIGNED_SHORT";
        break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        name += " UNSIGNED_INT";
        break;
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        name += " FLOAT";
        break;
    default:
        name += " componentType " + std::to_string(component_type);
        break;
    }
    return normalized ? name + " normalized" : name;
}

Result<std::vector<std::uint32_t>> read_uints_at(const tinygltf::Model& model, int buffer_view,
                                                 std::size_t byte_offset, std::size_t count,
                                                 int component_type) {
    const std::size_t size = component_size(component_type);
    Result<Range> range = view_range(model, buffer_view, byte_offset);
    if (!range) {
        return range.error();
    }
    if (size == 0 || !fits(count, size, size, range->size)) {
        return ink::error(ErrorKind::Internal, "integer data outside its bufferView");
    }
    std::vector<std::uint32_t> out(count);
    for (std::size_t i = 0; i < count; ++i) {
        out[i] = read_uint(range->data + i * size, component_type);
    }
    return out;
}

Result<std::vector<std::uint32_t>> read_sparse_indices(const tinygltf::Model& model,
                                                       const tinygltf::Accessor& accessor) {
    const auto& sparse = accessor.sparse;
    return read_uints_at(model, sparse.indices.bufferView,
                         static_cast<std::size_t>(sparse.indices.byteOffset),
                         static_cast<std::size_t>(sparse.count), sparse.indices.componentType);
}

Result<std::vector<float>> read_floats(const tinygltf::Model& model, int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        return ink::error(ErrorKind::Internal, "accessor index out of range");
    }
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    const std::size_t components = component_count(a.type);
    const std::size_t csize = component_size(a.componentType);
    if (components == 0 || csize == 0) {
        return ink::error(ErrorKind::Internal, "accessor format not readable");
    }
    std::vector<float> out(a.count * components, 0.0f);
    if (a.bufferView >= 0) {
        Result<Range> range = view_range(model, a.bufferView, a.byteOffset);
        if (!range) {
            return range.error();
        }
        const auto& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
        const std::size_t elem = csize * components;
        const std::size_t stride = view.byteStride != 0 ? view.byteStride : elem;
        if (!fits(a.count, stride, elem, range->size)) {
            return ink::error(ErrorKind::Internal, "accessor data outside its bufferView");
        }
        for (std::size_t i = 0; i < a.count; ++i) {
            const unsigned char* p = range->data + i * stride;
            for (std::size_t c = 0; c < components; ++c) {
                out[i * components + c] =
                    read_component(p + c * csize, a.componentType, a.normalized);
            }
        }
    }
    if (a.sparse.isSparse) {
        const auto count = static_cast<std::size_t>(a.sparse.count);
        Result<std::vector<std::uint32_t>> where = read_sparse_indices(model, a);
        if (!where) {
            return where.error();
        }
        Result<Range> values = view_range(model, a.sparse.values.bufferView,
                                          static_cast<std::size_t>(a.sparse.values.byteOffset));
        if (!values) {
            return values.error();
        }
        const std::size_t elem = csize * components;
        if (!fits(count, elem, elem, values->size)) {
            return ink::error(ErrorKind::Internal, "sparse values outside their bufferView");
        }
        for (std::size_t i = 0; i < count; ++i) {
            const std::uint32_t target = (*where)[i];
            if (target >= a.count) {
                return ink::error(ErrorKind::Internal, "sparse index out of range");
            }
            for (std::size_t c = 0; c < components; ++c) {
                out[target * components + c] = read_component(values->data + i * elem + c * csize,
                                                              a.componentType, a.normalized);
            }
        }
    }
    return out;
}

Result<std::vector<std::uint32_t>> read_uints(const tinygltf::Model& model, int index) {
    if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
        return ink::error(ErrorKind::Internal, "accessor index out of range");
    }
    const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
    if (a.type != TINYGLTF_TYPE_SCALAR || a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
        return ink::error(ErrorKind::Internal, "not an unsigned integer accessor");
    }
    std::vector<std::uint32_t> out(a.count, 0);
    if (a.bufferView >= 0) {
        Result<std::vector<std::uint32_t>> dense =
            read_uints_at(model, a.bufferView, a.byteOffset, a.count, a.componentType);
        if (!dense) {
            return dense.error();
        }
        out = std::move(*dense);
    }
    if (a.sparse.isSparse) {
        const auto count = static_cast<std::size_t>(a.sparse.count);
        Result<std::vector<std::uint32_t>> where = read_sparse_indices(model, a);
        Result<std::vector<std::uint32_t>> values = read_uints_at(
            model, a.sparse.values.bufferView, static_cast<std::size_t>(a.sparse.values.byteOffset),
            count, a.componentType);
        if (!where || !values) {
            return ink::error(ErrorKind::Internal, "sparse data outside its bufferView");
        }
        for (std::size_t i = 0; i < count; ++i) {
            if ((*where)[i] >= a.count) {
                return ink::error(ErrorKind::Internal, "sparse index out of range");
            }
            out[(*where)[i]] = (*values)[i];
        }
    }
    return out;
}

} // namespace ink::assets::detail
