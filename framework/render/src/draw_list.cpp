#include <ink/render/draw_list.hpp>

#include <algorithm>
#include <cstring>

namespace ink::render {

namespace {

// Monotonic 24-bit code of a non-negative distance (the float's bits keep their order).
std::uint64_t depth_code(float depth) {
    const float d = depth > 0.0f ? depth : 0.0f;
    std::uint32_t bits;
    std::memcpy(&bits, &d, sizeof(bits));
    return bits >> 8;
}

} // namespace

void DrawList::sort() {
    for (DrawItem& d : items) {
        const bool blend = (d.key.flags & KEY_ALPHA_BLEND) != 0;
        // blend flag | depth (front to back; inverted for blended draws) | material | mesh
        std::uint64_t depth = depth_code(d.depth);
        if (blend) {
            depth = 0xffffffu - depth;
        }
        d.sort_key = (std::uint64_t{blend ? 1u : 0u} << 63) | (depth << 32) |
                     (std::uint64_t{d.material.index & 0xffffu} << 16) | (d.mesh.index & 0xffffu);
    }
    std::stable_sort(items.begin(), items.end(), [](const DrawItem& a, const DrawItem& b) {
        const bool ab = (a.sort_key >> 63) != 0;
        const bool bb = (b.sort_key >> 63) != 0;
        if (ab != bb) {
            return bb;
        }
        if (ab) {
            // Blended: strictly back to front, whatever the pipeline (correct compositing).
            return a.sort_key < b.sort_key;
        }
        if (a.key.bits() != b.key.bits()) {
            return a.key.bits() < b.key.bits();
        }
        return a.sort_key < b.sort_key;
    });
}

} // namespace ink::render
