#include "pick.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ink::game {
namespace {

struct Span {
    float enter = 0.0f;
    float leave = 0.0f;
};

// Where a ray is inside an axis-aligned box (slab test); nullopt when it misses.
std::optional<Span> slabs(const glm::vec3& o, const glm::vec3& d, const glm::vec3& lo,
                          const glm::vec3& hi) {
    float enter = -std::numeric_limits<float>::infinity();
    float leave = std::numeric_limits<float>::infinity();
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(d[axis]) < 1e-12f) {
            if (o[axis] < lo[axis] || o[axis] > hi[axis]) {
                return std::nullopt; // parallel to this slab and outside it
            }
            continue;
        }
        float t0 = (lo[axis] - o[axis]) / d[axis];
        float t1 = (hi[axis] - o[axis]) / d[axis];
        if (t0 > t1) {
            std::swap(t0, t1);
        }
        enter = std::max(enter, t0);
        leave = std::min(leave, t1);
    }
    if (!(enter <= leave)) {
        return std::nullopt;
    }
    return Span{enter, leave};
}

} // namespace

std::optional<ecs::Entity> pick(std::span<const PickBox> boxes, const PickRay& ray) {
    std::optional<ecs::Entity> best;
    float best_enter = std::numeric_limits<float>::infinity();
    float best_volume = std::numeric_limits<float>::infinity();
    bool best_holds_surface = false;
    for (const PickBox& box : boxes) {
        const float det = glm::determinant(box.world);
        if (!std::isfinite(det) || std::abs(det) < 1e-20f) {
            continue; // flattened to nothing: there is nothing to point at
        }
        // In mesh space the ray keeps its parameter, so distances compare across boxes.
        const glm::mat4 inverse = glm::inverse(box.world);
        const glm::vec3 o(inverse * glm::vec4(ray.origin, 1.0f));
        const glm::vec3 d(inverse * glm::vec4(ray.direction, 0.0f));
        const std::optional<Span> span = slabs(o, d, box.lo, box.hi);
        if (!span || span->leave < 0.0f || span->enter > ray.max_distance) {
            continue;
        }
        const float enter = std::max(span->enter, 0.0f);
        const glm::vec3 size = box.hi - box.lo;
        const float volume = std::abs(det) * std::max(size.x, 1e-6f) * std::max(size.y, 1e-6f) *
                             std::max(size.z, 1e-6f);
        const bool holds = ray.surface && span->enter <= *ray.surface + PICK_TOLERANCE &&
                           span->leave >= *ray.surface - PICK_TOLERANCE;
        if (ray.surface && !holds && enter > *ray.surface + PICK_TOLERANCE) {
            continue; // behind the first surface
        }
        // Boxes holding the surface point beat those that do not; then the smaller, then the
        // nearer.
        bool better = false;
        if (holds != best_holds_surface) {
            better = holds;
        } else if (holds) {
            better = volume < best_volume || (volume == best_volume && enter < best_enter);
        } else {
            better = enter < best_enter || (enter == best_enter && volume < best_volume);
        }
        if (!best || better) {
            best = box.entity;
            best_enter = enter;
            best_volume = volume;
            best_holds_surface = holds;
        }
    }
    return best;
}

} // namespace ink::game
