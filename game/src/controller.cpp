#include "controller.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace ink::game {
namespace {

constexpr int MAX_SLIDES = 4;
constexpr int MAX_PUSHES = 4;

glm::vec2 move_towards(const glm::vec2& from, const glm::vec2& to, float max_delta) {
    const glm::vec2 d = to - from;
    const float length = glm::length(d);
    return length <= max_delta || length < 1e-9f ? to : from + d * (max_delta / length);
}

float horizontal(const glm::vec3& v) {
    return std::sqrt(v.x * v.x + v.z * v.z);
}

float wrap_degrees(float a) {
    a = std::fmod(a, 360.0f);
    if (a > 180.0f) {
        a -= 360.0f;
    } else if (a <= -180.0f) {
        a += 360.0f;
    }
    return a;
}

} // namespace

CharacterController::CharacterController(const CollisionWorld& world,
                                         const ControllerSettings& settings, const glm::vec3& feet,
                                         float yaw_deg)
    : m_world(world), m_settings(settings),
      m_min_ground_y(std::cos(glm::radians(settings.max_slope_deg)) - 1e-3f) {
    m_state.yaw_deg = wrap_degrees(yaw_deg);
    teleport(feet);
}

void CharacterController::teleport(const glm::vec3& feet) {
    m_state.feet = feet + glm::vec3(0.0f, 2.0f * m_settings.skin, 0.0f);
    m_state.velocity = glm::vec3(0.0f);
    depenetrate();
    find_ground(m_settings.step_height + 2.0f * m_settings.skin);
}

void CharacterController::look(float dyaw_deg, float dpitch_deg) {
    m_state.yaw_deg = wrap_degrees(m_state.yaw_deg + dyaw_deg);
    m_state.pitch_deg = std::clamp(m_state.pitch_deg + dpitch_deg, -89.0f, 89.0f);
}

glm::vec3 CharacterController::eye() const {
    return m_state.feet + glm::vec3(0.0f, m_settings.eye_height, 0.0f);
}

glm::vec3 CharacterController::forward() const {
    const float yaw = glm::radians(m_state.yaw_deg);
    const float pitch = glm::radians(m_state.pitch_deg);
    return {-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

glm::quat CharacterController::view_rotation() const {
    return glm::angleAxis(glm::radians(m_state.yaw_deg), glm::vec3(0.0f, 1.0f, 0.0f)) *
           glm::angleAxis(glm::radians(m_state.pitch_deg), glm::vec3(1.0f, 0.0f, 0.0f));
}

bool CharacterController::walkable(const glm::vec3& normal) const {
    return normal.y >= m_min_ground_y;
}

CharacterController::Slide CharacterController::slide(glm::vec3 feet, glm::vec3 displacement,
                                                      glm::vec3 velocity, bool on_ground) const {
    const Capsule& capsule = m_settings.capsule;
    const float skin = m_settings.skin;
    const glm::vec3 start = feet;
    const glm::vec3 wanted = displacement;
    Slide out;
    glm::vec3 planes[MAX_SLIDES];
    int plane_count = 0;
    for (int i = 0; i < MAX_SLIDES; ++i) {
        const float length = glm::length(displacement);
        if (length < 1e-6f) {
            break;
        }
        const SweepHit hit = m_world.sweep(capsule, feet, feet + displacement);
        if (!hit.hit) {
            feet += displacement;
            break;
        }
        // Up to the surface, then back along the way we came until `skin` clear of it.
        const glm::vec3 dir = displacement / length;
        const float approach = std::max(glm::dot(-dir, hit.normal), 0.25f);
        const float reach = hit.fraction * length;
        const float advance = std::max(reach - skin / approach, 0.0f);
        feet += dir * advance;
        glm::vec3 remaining = dir * (length - advance);

        glm::vec3 n = hit.normal;
        if (on_ground && !walkable(n)) {
            // Walking into something too steep: it is a wall; never slide up (or down) it.
            out.blocked = true;
            const glm::vec3 flat(n.x, 0.0f, n.z);
            if (glm::length(flat) > 1e-4f) {
                n = glm::normalize(flat);
            }
        }
        remaining -= n * glm::dot(remaining, n);
        velocity -= n * std::min(glm::dot(velocity, n), 0.0f);
        // In a crease between this plane and an earlier one: move along their common edge.
        for (int p = 0; p < plane_count; ++p) {
            if (glm::dot(remaining, planes[p]) < -1e-6f) {
                const glm::vec3 edge = glm::cross(planes[p], n);
                const float edge_length = glm::length(edge);
                if (edge_length < 1e-4f) {
                    remaining = glm::vec3(0.0f);
                    velocity = glm::vec3(0.0f);
                } else {
                    const glm::vec3 e = edge / edge_length;
                    remaining = e * glm::dot(remaining, e);
                    velocity = e * glm::dot(velocity, e);
                }
                break;
            }
        }
        planes[plane_count++] = n;
        if (glm::dot(remaining, wanted) <= 0.0f) {
            break; // never bounce back against the intended direction
        }
        displacement = remaining;
    }
    out.feet = feet;
    out.velocity = velocity;
    out.travelled = horizontal(feet - start);
    return out;
}

void CharacterController::depenetrate() {
    for (int i = 0; i < MAX_PUSHES; ++i) {
        const std::vector<Contact> contacts = m_world.contacts(m_settings.capsule, m_state.feet);
        if (contacts.empty()) {
            return;
        }
        const Contact& c = contacts.front();
        m_state.feet += c.normal * (c.depth + m_settings.skin);
        m_state.velocity -= c.normal * std::min(glm::dot(m_state.velocity, c.normal), 0.0f);
    }
}

std::optional<glm::vec3> CharacterController::support(const glm::vec3& feet, const SweepHit& hit,
                                                      float distance) const {
    if (!hit.hit) {
        return std::nullopt;
    }
    // The capsule's rounded bottom meets edges with a tilted contact normal; what it stands on
    // is the face under the contact: a short ray down just beside the contact point, on the side
    // away from the capsule's axis (the top of a step, not its riser).
    const glm::vec3 bottom = feet - glm::vec3(0.0f, distance, 0.0f);
    glm::vec3 out(hit.point.x - bottom.x, 0.0f, hit.point.z - bottom.z);
    const float off_axis = glm::length(out);
    out = off_axis > 1e-4f ? out / off_axis : glm::vec3(0.0f);
    const glm::vec3 probe = hit.point + out * 0.02f;
    const RayHit face =
        m_world.ray(probe + glm::vec3(0.0f, 0.05f, 0.0f), probe - glm::vec3(0.0f, 0.05f, 0.0f));
    if (face.hit && walkable(face.normal) && off_axis < m_settings.capsule.radius * 0.98f) {
        return face.normal;
    }
    if (walkable(hit.normal)) {
        return hit.normal;
    }
    // Touching something steep beside while standing on flat ground under the axis.
    const RayHit axis =
        m_world.ray(bottom + glm::vec3(0.0f, 0.05f, 0.0f), bottom - glm::vec3(0.0f, 0.03f, 0.0f));
    if (axis.hit && walkable(axis.normal)) {
        return axis.normal;
    }
    return std::nullopt;
}

void CharacterController::find_ground(float reach) {
    const glm::vec3 down(0.0f, -reach, 0.0f);
    const SweepHit hit = m_world.sweep(m_settings.capsule, m_state.feet, m_state.feet + down);
    const float drop = std::max(hit.fraction * reach - m_settings.skin, 0.0f);
    if (const std::optional<glm::vec3> ground = support(m_state.feet, hit, drop)) {
        m_state.feet.y -= drop;
        m_state.grounded = true;
        m_state.ground_normal = *ground;
        m_state.velocity.y = std::max(m_state.velocity.y, 0.0f);
        return;
    }
    m_state.grounded = false;
    m_state.ground_normal = glm::vec3(0.0f, 1.0f, 0.0f);
}

void CharacterController::step(const MoveIntent& intent, float dt) {
    const ControllerSettings& s = m_settings;
    depenetrate();

    // Velocity: accelerate towards the wished horizontal velocity; gravity when airborne.
    glm::vec2 move = intent.move;
    if (glm::length(move) > 1.0f) {
        move = glm::normalize(move);
    }
    const float yaw = glm::radians(m_state.yaw_deg);
    const glm::vec3 forward(-std::sin(yaw), 0.0f, -std::cos(yaw));
    const glm::vec3 right(std::cos(yaw), 0.0f, -std::sin(yaw));
    const glm::vec3 wish =
        (forward * move.y + right * move.x) * (intent.run ? s.run_speed : s.walk_speed);
    const bool was_grounded = m_state.grounded;
    const glm::vec2 vh = move_towards({m_state.velocity.x, m_state.velocity.z}, {wish.x, wish.z},
                                      (was_grounded ? s.ground_accel : s.air_accel) * dt);
    m_state.velocity.x = vh.x;
    m_state.velocity.z = vh.y;
    const bool jump = intent.jump && !m_jump_was_down && was_grounded;
    m_jump_was_down = intent.jump;
    if (jump) {
        m_state.velocity.y = s.jump_speed;
        m_state.grounded = false;
    } else if (was_grounded) {
        m_state.velocity.y = 0.0f;
    } else {
        m_state.velocity.y = std::max(m_state.velocity.y - s.gravity * dt, -s.max_fall_speed);
    }

    // Horizontal move; on the ground, when something steep blocks it, try stepping over it.
    const glm::vec3 start = m_state.feet;
    const glm::vec3 along(vh.x * dt, 0.0f, vh.y * dt);
    const bool on_ground = was_grounded && !jump;
    Slide chosen = slide(start, along, m_state.velocity, on_ground);
    if (on_ground && chosen.blocked) {
        const SweepHit up = m_world.sweep(s.capsule, start, start + glm::vec3(0, s.step_height, 0));
        const float lift = std::max((up.hit ? up.fraction : 1.0f) * s.step_height - s.skin, 0.0f);
        const Slide over =
            slide(start + glm::vec3(0.0f, lift, 0.0f), along, m_state.velocity, true);
        const float reach = lift + s.skin;
        const SweepHit down =
            m_world.sweep(s.capsule, over.feet, over.feet - glm::vec3(0.0f, reach, 0.0f));
        const float drop = std::max(down.fraction * reach - s.skin, 0.0f);
        // Only onto what a step reaches: a contact higher than step_height is a wall's top
        // edge met by the rounded bottom, not a step.
        const bool low_enough = down.point.y <= start.y + s.step_height + s.skin;
        if (over.travelled > chosen.travelled + 1e-3f && low_enough &&
            support(over.feet, down, drop)) {
            chosen = over;
            chosen.feet.y -= drop;
        }
    }
    m_state.feet = chosen.feet;
    m_state.velocity.x = chosen.velocity.x;
    m_state.velocity.z = chosen.velocity.z;

    // Vertical move: falling or rising, sliding along whatever it meets.
    if (m_state.velocity.y != 0.0f) {
        const float vy = m_state.velocity.y;
        const Slide fall =
            slide(m_state.feet, glm::vec3(0.0f, vy * dt, 0.0f), m_state.velocity, false);
        m_state.feet = fall.feet;
        m_state.velocity = fall.velocity;
        if (vy > 0.0f && fall.velocity.y < vy) {
            m_state.velocity.y = std::min(fall.velocity.y, 0.0f); // bumped a ceiling
        }
    }

    // Stay on the ground while walking (down stairs and slopes); else only touch it.
    if (on_ground) {
        find_ground(s.step_height + s.skin);
    } else if (m_state.velocity.y <= 0.0f) {
        find_ground(2.0f * s.skin);
    } else {
        m_state.grounded = false;
    }
}

} // namespace ink::game
