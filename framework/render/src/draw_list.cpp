#include <ink/render/draw_list.hpp>

#include <algorithm>

namespace ink::render {

void DrawList::sort() {
    for (DrawItem& d : items) {
        // blended last | pipeline key | material | mesh. The key's 64 bits do not fit beside
        // the others, so sort on a tuple of (blend, key, material, mesh) packed below.
        const std::uint64_t blend = (d.key.flags & KEY_ALPHA_BLEND) != 0 ? 1 : 0;
        d.sort_key = (blend << 63) | (std::uint64_t{d.material.index & 0xfffffu} << 20) |
                     (d.mesh.index & 0xfffffu);
    }
    std::stable_sort(items.begin(), items.end(), [](const DrawItem& a, const DrawItem& b) {
        const bool ab = (a.sort_key >> 63) != 0;
        const bool bb = (b.sort_key >> 63) != 0;
        if (ab != bb) {
            return bb;
        }
        if (a.key.bits() != b.key.bits()) {
            return a.key.bits() < b.key.bits();
        }
        return a.sort_key < b.sort_key;
    });
}

} // namespace ink::render
