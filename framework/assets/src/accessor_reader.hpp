#pragma once
// glTF accessor layout helpers and readers. Readers assume validate_buffers() accepted the
// accessor, and still check every range they touch (a failed check is an Internal error).

#include <ink/core/result.hpp>

#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ink::assets::detail {

/// Bytes of one component (0 for a component type glTF 2.0 does not allow).
std::size_t component_size(int component_type);
/// Components in one element of an accessor type (0 for an unknown type).
std::size_t component_count(int type);
/// Bytes of one element, with the column padding glTF requires for byte and short matrices.
std::size_t element_size(int type, int component_type);
/// Bytes the last element occupies: element_size() without a matrix's trailing column padding.
std::size_t element_span(int type, int component_type);
/// "VEC3 FLOAT"-style name for messages.
std::string format_name(int type, int component_type, bool normalized);

/// Reads an accessor as `components` floats per element: normalized integers map to [0, 1] or
/// [-1, 1], others convert as they are; sparse values applied; no bufferView reads zeros.
Result<std::vector<float>> read_floats(const tinygltf::Model& model, int accessor);

/// Reads an unsigned integer accessor (indices, sparse indices) as 32-bit values.
Result<std::vector<std::uint32_t>> read_uints(const tinygltf::Model& model, int accessor);

/// Reads `count` tightly packed unsigned integers of `component_type` from a bufferView.
Result<std::vector<std::uint32_t>> read_uints_at(const tinygltf::Model& model, int buffer_view,
                                                 std::size_t byte_offset, std::size_t count,
                                                 int component_type);

/// Reads a sparse accessor's indices (read_uints_at() on its sparse.indices).
Result<std::vector<std::uint32_t>> read_sparse_indices(const tinygltf::Model& model,
                                                       const tinygltf::Accessor& accessor);

} // namespace ink::assets::detail
