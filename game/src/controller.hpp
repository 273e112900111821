#pragma once
// The first-person character controller: a capsule that walks, runs, jumps and falls through
// the level by collide-and-slide on CollisionWorld's sweeps, steps up onto steps up to
// step_height, snaps down onto stairs and slopes while walking, and treats slopes steeper than
// max_slope_deg as walls. One call of step() is one fixed simulation step.

#include "collision_world.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>

namespace ink::game {

/// Vertical field of view of the player's camera (the game's and the capture's walk).
inline constexpr float PLAYER_FOV_DEG = 65.0f;

/// Tuning of the controller (metres, seconds, degrees).
struct ControllerSettings {
    Capsule capsule{0.3f, 1.8f};
    float eye_height = 1.62f;  ///< above the feet
    float step_height = 0.35f; ///< highest step walked up without jumping
    float max_slope_deg = 45.0f;
    float walk_speed = 4.0f;
    float run_speed = 7.0f;
    float jump_speed = 5.0f; ///< upwards, at take-off (0.83 m high with the default gravity)
    float gravity = 15.0f;
    float ground_accel = 50.0f; ///< towards the wished velocity, on the ground
    float air_accel = 10.0f;
    float max_fall_speed = 40.0f;
    float skin = 0.01f; ///< gap kept between the capsule and every surface
};

/// What the player wants this step.
struct MoveIntent {
    glm::vec2 move{0.0f}; ///< x: right, y: forward, each in [-1, 1] (longer is normalised)
    bool run = false;
    bool jump = false; ///< held; a jump starts on the step it goes down while grounded
};

/// Where the player is.
struct ControllerState {
    glm::vec3 feet{0.0f}; ///< the capsule's lowest point
    glm::vec3 velocity{0.0f};
    float yaw_deg = 0.0f;   ///< about +Y; 0 looks along -Z, positive turns left
    float pitch_deg = 0.0f; ///< positive looks up, within [-89, 89]
    bool grounded = false;
    glm::vec3 ground_normal{0.0f, 1.0f, 0.0f};
};

/// Moves one capsule through a CollisionWorld (which must outlive it).
class CharacterController {
  public:
    CharacterController(const CollisionWorld& world, const ControllerSettings& settings,
                        const glm::vec3& feet, float yaw_deg);

    /// Turns the view (degrees; pitch is clamped, yaw wraps into (-180, 180]).
    void look(float dyaw_deg, float dpitch_deg);
    /// One fixed step of `dt` seconds.
    void step(const MoveIntent& intent, float dt);

    [[nodiscard]] const ControllerState& state() const { return m_state; }
    [[nodiscard]] const ControllerSettings& settings() const { return m_settings; }
    /// The eye position.
    [[nodiscard]] glm::vec3 eye() const;
    /// Unit view direction from yaw and pitch.
    [[nodiscard]] glm::vec3 forward() const;
    /// The view's rotation: a camera with it looks along forward() (down its -Z axis).
    [[nodiscard]] glm::quat view_rotation() const;
    /// Puts the player somewhere (tests); velocity cleared, ground found on the next step.
    void teleport(const glm::vec3& feet);

  private:
    struct Slide {
        glm::vec3 feet;
        glm::vec3 velocity;
        bool blocked = false;   ///< met a surface too steep to walk on
        float travelled = 0.0f; ///< horizontal distance covered
    };
    Slide slide(glm::vec3 feet, glm::vec3 displacement, glm::vec3 velocity, bool on_ground) const;
    bool walkable(const glm::vec3& normal) const;
    /// The walkable surface under a downward sweep's hit from `feet`, if it stands on one.
    std::optional<glm::vec3> support(const glm::vec3& feet, const SweepHit& hit,
                                     float distance) const;
    void depenetrate();
    void find_ground(float reach);

    const CollisionWorld& m_world;
    ControllerSettings m_settings;
    ControllerState m_state;
    float m_min_ground_y; ///< cos(max_slope_deg)
    bool m_jump_was_down = false;
};

} // namespace ink::game
