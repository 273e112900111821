#include "courtyard.hpp"

#include "shapes.hpp"

#include <ink/render/procedural.hpp>

#include <glm/gtc/constants.hpp>

#include <map>
#include <string>

namespace ink::levelgen {
namespace {

using nlohmann::json;

// Ink colour of every outline: a warm near-black, like sepia ink.
const json INK = {0.1, 0.08, 0.06};

// The looks, as node extras (docs/assets.md): one per family of objects.
json ground_look() {
    return {{"inkwell", {{"style", "cel-hsl"}, {"shades", 4}}}};
}
json architecture_look() {
    return {{"inkwell",
             {{"style", "hatch"},
              {"hatch_scale", 1.0},
              {"outline", {{"method", "edges"}, {"width", 1.5}, {"color", INK}}}}}};
}
json prop_look() {
    return {{"inkwell",
             {{"style", "cel-bands"},
              {"bands", 3},
              {"outline", {{"method", "hull"}, {"width", 2.0}, {"color", INK}}}}}};
}
json sculpture_look() {
    return {{"inkwell",
             {{"style", "combined"},
              {"shades", 4},
              {"hatch_scale", 2.0},
              {"outline", {{"method", "hull"}, {"width", 2.5}, {"color", INK}}}}}};
}
json water_look() {
    return {{"inkwell", {{"style", "cel-rgb"}, {"shades", 5}}}};
}
json plain_look() {
    return {{"inkwell", {{"style", "plain"}}}};
}
// Drawn but not collided with (decals on the ground, foliage above head height).
json no_collide(json look) {
    look["collide"] = false;
    return look;
}

glm::quat yaw(float degrees) {
    return glm::angleAxis(glm::radians(degrees), glm::vec3(0.0f, 1.0f, 0.0f));
}

class Level {
  public:
    // A material per name, made on first use.
    int material(const std::string& name, const glm::vec3& color) {
        auto [it, made] = m_materials.try_emplace(name, 0);
        if (made) {
            it->second = m_b.material(name, color);
        }
        return it->second;
    }
    // A mesh in a material; returns the mesh index for instances.
    int mesh(const std::string& name, const scene::MeshData& data, int material) {
        return m_b.mesh(name, data, material);
    }
    // A node drawing `mesh`.
    int place(const std::string& name, int mesh, const json& look, const glm::vec3& at,
              const glm::quat& rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
              const glm::vec3& scale = glm::vec3(1.0f)) {
        NodeDesc n;
        n.name = name;
        n.mesh = mesh;
        n.translation = at;
        n.rotation = rotation;
        n.scale = scale;
        n.extras = look;
        return m_b.node(n);
    }
    // A one-off object: its own mesh and node.
    int object(const std::string& name, const scene::MeshData& data, int material, const json& look,
               const glm::vec3& at = glm::vec3(0.0f),
               const glm::quat& rotation = glm::quat(1.0f, 0.0f, 0.0f, 0.0f)) {
        return place(name, mesh(name, data, material), look, at, rotation);
    }
    GltfBuilder& builder() { return m_b; }

  private:
    GltfBuilder m_b;
    std::map<std::string, int> m_materials;
};

// Colours (linear RGB), chosen together: warm stone, terracotta, grass, wood, sepia ink.
struct Palette {
    glm::vec3 grass{0.24f, 0.44f, 0.17f};
    glm::vec3 path{0.70f, 0.62f, 0.48f};
    glm::vec3 wall{0.80f, 0.73f, 0.60f};
    glm::vec3 coping{0.62f, 0.56f, 0.48f};
    glm::vec3 gate{0.78f, 0.64f, 0.50f};
    glm::vec3 platform{0.70f, 0.62f, 0.52f};
    glm::vec3 steps{0.76f, 0.69f, 0.58f};
    glm::vec3 column{0.90f, 0.87f, 0.80f};
    glm::vec3 roof{0.72f, 0.32f, 0.20f};
    glm::vec3 knot{0.86f, 0.26f, 0.20f};
    glm::vec3 plinth{0.72f, 0.72f, 0.74f};
    glm::vec3 wood{0.62f, 0.42f, 0.24f};
    glm::vec3 dark_wood{0.45f, 0.29f, 0.16f};
    glm::vec3 bark{0.40f, 0.27f, 0.16f};
    glm::vec3 leaves{0.33f, 0.58f, 0.26f};
    glm::vec3 pine{0.20f, 0.45f, 0.30f};
    glm::vec3 water{0.25f, 0.50f, 0.75f};
    glm::vec3 brass{0.85f, 0.68f, 0.30f};
};

// A bench along X, seat 0.45 m high, its back towards -Z.
scene::MeshData bench_mesh() {
    scene::MeshData m;
    append(m, make_box({-0.8f, 0.40f, -0.22f}, {0.8f, 0.47f, 0.22f}));   // seat
    append(m, make_box({-0.75f, 0.0f, -0.18f}, {-0.65f, 0.40f, 0.18f})); // legs
    append(m, make_box({0.65f, 0.0f, -0.18f}, {0.75f, 0.40f, 0.18f}));
    append(m, make_box({-0.8f, 0.55f, -0.24f}, {0.8f, 0.90f, -0.18f})); // back rest
    append(m, make_box({-0.75f, 0.47f, -0.24f}, {-0.68f, 0.55f, -0.18f}));
    append(m, make_box({0.68f, 0.47f, -0.24f}, {0.75f, 0.55f, -0.18f}));
    return m;
}

// A column with a square base and capital, standing on y = 0, `height` tall in all.
scene::MeshData pillar_mesh(float radius, float height) {
    scene::MeshData m;
    const float block = radius * 1.45f;
    append(m, make_box({-block, 0.0f, -block}, {block, 0.25f, block}));
    append(m, make_column(radius, height - 0.5f, 24), {0.0f, 0.25f, 0.0f});
    append(m, make_box({-block, height - 0.25f, -block}, {block, height, block}));
    return m;
}

void ground_and_paths(Level& l, const Palette& c) {
    const int grass = l.material("grass", c.grass);
    const int path = l.material("path stone", c.path);
    l.object("ground", make_box({-18.0f, -0.5f, -14.0f}, {18.0f, 0.0f, 14.0f}), grass,
             ground_look());
    // Paths are 2 cm decals on the ground: walked over, not collided with.
    const float y = 0.02f;
    l.object("path main", make_box({-1.3f, 0.0f, -6.2f}, {1.3f, y, 13.4f}), path,
             no_collide(ground_look()));
    l.object("path east", make_box({1.3f, 0.0f, 2.7f}, {8.0f, y, 4.7f}), path,
             no_collide(ground_look()));
    l.object("path west", make_box({-11.6f, 0.0f, 2.7f}, {-1.3f, y, 4.7f}), path,
             no_collide(ground_look()));
    l.object("path ramp", make_box({13.0f, 0.0f, 11.5f}, {15.6f, y, 12.4f}), path,
             no_collide(ground_look()));
    l.object("plaza", make_column(3.2f, 0.03f, 48), path, no_collide(ground_look()),
             {0.0f, 0.0f, 4.0f});
    l.object("garden ring", make_column(3.4f, 0.025f, 48), path, no_collide(ground_look()),
             {0.0f, 0.0f, -8.5f});
}

void walls(Level& l, const Palette& c) {
    const int wall = l.material("wall", c.wall);
    const int coping = l.material("coping", c.coping);
    const float h = 3.6f;
    struct Run {
        const char* name;
        glm::vec3 lo, hi;
    };
    const Run runs[] = {
        {"wall south", {-18.0f, 0.0f, 13.4f}, {18.0f, h, 14.0f}},
        {"wall north", {-18.0f, 0.0f, -14.0f}, {18.0f, h, -13.4f}},
        {"wall west", {-18.0f, 0.0f, -13.4f}, {-17.4f, h, 13.4f}},
        {"wall east", {17.4f, 0.0f, -13.4f}, {18.0f, h, 13.4f}},
        {"wall inner west", {-17.4f, 0.0f, -3.3f}, {-2.6f, h, -2.7f}},
        {"wall inner east", {2.6f, 0.0f, -3.3f}, {17.4f, h, -2.7f}},
    };
    for (const Run& r : runs) {
        l.object(r.name, make_box(r.lo, r.hi), wall, architecture_look());
        const glm::vec3 grow(0.1f, 0.0f, 0.1f);
        l.object(std::string(r.name) + " coping",
                 make_box(glm::vec3(r.lo.x, h, r.lo.z) - grow,
                          glm::vec3(r.hi.x, h + 0.2f, r.hi.z) + grow),
                 coping, architecture_look());
    }
    // The gatehouse: a round-headed arch 2.6 m wide between the court and the garden.
    const int gate = l.material("gate stone", c.gate);
    l.object("gatehouse arch", make_arch_wall(5.2f, 5.0f, 1.2f, 2.6f, 2.5f, 24), gate,
             architecture_look(), {0.0f, 0.0f, -3.0f});
    l.object("gatehouse cap", make_box({-2.8f, 5.0f, -3.8f}, {2.8f, 5.25f, -2.2f}), coping,
             architecture_look());
    const int finial = l.mesh("finial", make_cone(0.32f, 0.9f, 16), coping);
    l.place("finial west", finial, architecture_look(), {-2.25f, 5.25f, -3.0f});
    l.place("finial east", finial, architecture_look(), {2.25f, 5.25f, -3.0f});
}

void platform(Level& l, const Palette& c) {
    const int stone = l.material("platform stone", c.platform);
    const int steps = l.material("step stone", c.steps);
    // A 1.5 m terrace in the south-east corner; its north and west edges are a sheer drop.
    l.object("platform", make_box({10.0f, 0.0f, 0.0f}, {17.4f, 1.5f, 7.0f}), stone,
             architecture_look());
    // Stairs up its west side: five 0.25 m steps and the platform edge make six risers.
    l.object("stairs", make_stairs(5, 0.25f, 0.4f, 2.4f), steps, architecture_look(),
             {8.0f, 0.0f, 3.7f});
    // A ramp down its south side, 1.5 m over 4.5 m (18.4 degrees), rising towards -Z.
    l.object("ramp", make_ramp(4.5f, 1.5f, 2.6f), steps, architecture_look(), {14.3f, 0.0f, 11.5f},
             yaw(90.0f));
}

void portico(Level& l, const Palette& c) {
    const int column = l.material("column", c.column);
    const int roof = l.material("roof tiles", c.roof);
    const int pillar = l.mesh("portico pillar", pillar_mesh(0.3f, 3.2f), column);
    const float zs[] = {-1.4f, 2.2f, 5.8f, 9.4f, 12.8f};
    for (int i = 0; i < 5; ++i) {
        l.place("portico pillar " + std::to_string(i + 1), pillar, architecture_look(),
                {-12.0f, 0.0f, zs[i]});
    }
    l.object("portico beam", make_box({-12.45f, 3.2f, -2.7f}, {-11.55f, 3.55f, 13.4f}), column,
             architecture_look());
    l.object("portico roof", make_box({-17.4f, 3.55f, -2.7f}, {-11.3f, 3.8f, 13.4f}), roof,
             architecture_look());
    // Two pillars flanking the main path.
    const int lamp_pillar = l.mesh("path pillar", pillar_mesh(0.26f, 2.6f), column);
    l.place("path pillar west", lamp_pillar, architecture_look(), {-3.2f, 0.0f, 9.0f});
    l.place("path pillar east", lamp_pillar, architecture_look(), {3.2f, 0.0f, 9.0f});
}

void sculpture(Level& l, const Palette& c) {
    l.object("plinth", make_column(0.95f, 0.9f, 32), l.material("plinth", c.plinth),
             architecture_look(), {0.0f, 0.0f, 4.0f});
    // The (2, 3) torus knot, stood up and raised above the plinth.
    scene::MeshData knot = render::make_torus_knot(2, 3, 0.2f, 256, 24);
    const float s = 1.25f;
    const glm::quat tilt = glm::angleAxis(glm::radians(70.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    float lowest = 1e9f;
    for (const scene::Vertex& v : knot.vertices) {
        lowest = std::min(lowest, (tilt * (v.position * s)).y);
    }
    const int mesh = l.mesh("knot", knot, l.material("knot", c.knot));
    l.place("sculpture knot", mesh, sculpture_look(), {0.0f, 0.9f + 0.12f - lowest, 4.0f}, tilt,
            glm::vec3(s));
}

void props(Level& l, const Palette& c) {
    const int wood = l.material("wood", c.wood);
    const int dark = l.material("dark wood", c.dark_wood);
    const int crate = l.mesh("crate", make_box({-0.4f, 0.0f, -0.4f}, {0.4f, 0.8f, 0.4f}), wood);
    const int bench = l.mesh("bench", bench_mesh(), dark);
    const int barrel = l.mesh("barrel", make_column(0.36f, 0.95f, 20), dark);
    // On the platform.
    l.place("crate 1", crate, prop_look(), {16.4f, 1.5f, 0.9f});
    l.place("crate 2", crate, prop_look(), {16.5f, 1.5f, 1.85f}, yaw(12.0f));
    l.place("crate 3", crate, prop_look(), {16.45f, 2.3f, 1.35f}, yaw(35.0f));
    l.place("bench platform", bench, prop_look(), {13.2f, 1.5f, 1.0f}, yaw(180.0f));
    // Under the portico.
    l.place("bench portico 1", bench, prop_look(), {-16.7f, 0.0f, 4.0f}, yaw(90.0f));
    l.place("bench portico 2", bench, prop_look(), {-16.7f, 0.0f, 7.6f}, yaw(90.0f));
    l.place("barrel 1", barrel, prop_look(), {-16.6f, 0.0f, 12.4f});
    l.place("barrel 2", barrel, prop_look(), {-15.8f, 0.0f, 12.7f});
    l.place("barrel 3", barrel, prop_look(), {-16.7f, 0.0f, 11.6f});
    l.place("crate 4", crate, prop_look(), {-16.6f, 0.0f, -1.8f}, yaw(8.0f));
    l.place("crate 5", crate, prop_look(), {-15.7f, 0.0f, -2.0f}, yaw(-20.0f));
    // In the court and the garden.
    l.place("crate 6", crate, prop_look(), {5.0f, 0.0f, 12.6f}, yaw(20.0f));
    l.place("bench garden south", bench, prop_look(), {3.6f, 0.0f, -5.2f}, yaw(180.0f));
    l.place("bench garden west", bench, prop_look(), {-4.2f, 0.0f, -8.5f}, yaw(90.0f));
    l.place("bench court", bench, prop_look(), {-5.5f, 0.0f, 5.9f});
}

void garden(Level& l, const Palette& c) {
    const int bark = l.material("bark", c.bark);
    const int leaves = l.material("leaves", c.leaves);
    const int pine = l.material("pine needles", c.pine);
    // The fountain: a stone basin, a water surface, a plain spout.
    l.object("fountain basin", make_column(2.2f, 0.55f, 48), l.material("basin", c.plinth),
             architecture_look(), {0.0f, 0.0f, -8.5f});
    l.object("fountain water", make_column(1.95f, 0.02f, 48), l.material("water", c.water),
             no_collide(water_look()), {0.0f, 0.545f, -8.5f});
    l.object("fountain spout", make_column(0.22f, 1.3f, 20), l.material("brass", c.brass),
             plain_look(), {0.0f, 0.55f, -8.5f});
    l.object("fountain bowl", render::make_sphere(0.4f, 24, 12), l.material("brass", c.brass),
             plain_look(), {0.0f, 1.95f, -8.5f});
    // A round tree: trunk and a cluster of spheres (above head height: not collided with).
    l.object("tree trunk", make_column(0.35f, 3.0f, 16), bark, prop_look(), {-8.5f, 0.0f, -8.5f});
    const int crown = l.mesh("tree crown", render::make_sphere(1.0f, 24, 14), leaves);
    const glm::vec4 balls[] = {{0.0f, 4.1f, 0.0f, 1.9f},
                               {1.3f, 3.4f, 0.8f, 1.35f},
                               {-1.2f, 3.6f, -0.6f, 1.3f},
                               {0.3f, 5.2f, -0.4f, 1.2f}};
    int i = 0;
    for (const glm::vec4& b : balls) {
        l.place("tree crown " + std::to_string(++i), crown, no_collide(prop_look()),
                glm::vec3(-8.5f, 0.0f, -8.5f) + glm::vec3(b), glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
                glm::vec3(b.w));
    }
    // Pines: a trunk and three cones each.
    const int pine_trunk = l.mesh("pine trunk", make_column(0.2f, 1.3f, 12), bark);
    const int cone = l.mesh("pine cone", make_cone(1.0f, 1.0f, 20), pine);
    const glm::vec3 pines[] = {{8.5f, 0.0f, -9.5f}, {12.0f, 0.0f, -6.8f}, {15.9f, 1.5f, 5.5f}};
    i = 0;
    for (const glm::vec3& at : pines) {
        const std::string name = "pine " + std::to_string(++i);
        l.place(name + " trunk", pine_trunk, prop_look(), at);
        const glm::vec3 tiers[] = {{1.5f, 2.1f, 1.0f}, {1.15f, 1.8f, 2.1f}, {0.8f, 1.5f, 3.1f}};
        int t = 0;
        for (const glm::vec3& tier : tiers) {
            ++t;
            l.place(name + " tier " + std::to_string(t), cone, no_collide(prop_look()),
                    at + glm::vec3(0.0f, tier.z, 0.0f), yaw(17.0f * static_cast<float>(t)),
                    glm::vec3(tier.x, tier.y, tier.x));
        }
    }
}

void lights_and_spawn(Level& l) {
    GltfBuilder& b = l.builder();
    // A high sun (so its highlight on the ground shows only looking steeply down), a cool sky
    // fill from the other side and a warm bounce from the ground: no face is left flat grey.
    const struct {
        const char* name;
        glm::vec3 color;
        float lux;
        glm::vec3 direction;
    } directional[] = {
        {"sun", {1.0f, 0.94f, 0.82f}, 0.8f, {-0.32f, -0.9f, -0.3f}},
        {"sky fill", {0.36f, 0.39f, 0.48f}, 1.0f, {0.55f, -0.45f, 0.7f}},
        {"ground bounce", {0.22f, 0.19f, 0.15f}, 1.0f, {-0.2f, 1.0f, 0.15f}},
    };
    for (const auto& d : directional) {
        NodeDesc n;
        n.name = d.name;
        n.light = b.light(d.name, LightKind::Directional, d.color, d.lux);
        n.rotation = facing(d.direction);
        b.node(n);
    }
    const int lantern = b.light("lantern", LightKind::Point, {1.0f, 0.78f, 0.5f}, 1.5f);
    // One lantern, under the portico roof (point lights make rings in the cel styles: one is a
    // feature, more are noise).
    const glm::vec3 lanterns[] = {{-14.5f, 3.2f, 5.8f}};
    int i = 0;
    for (const glm::vec3& at : lanterns) {
        NodeDesc n;
        n.name = "lantern " + std::to_string(++i);
        n.light = lantern;
        n.translation = at;
        b.node(n);
    }
    // The player starts on the main path facing north, the arch ahead.
    NodeDesc spawn;
    spawn.name = "spawn";
    spawn.translation = {0.0f, 0.0f, 12.6f};
    spawn.extras = {{"spawn", true}};
    b.node(spawn);
}

} // namespace

GltfBuilder build_courtyard() {
    Level level;
    const Palette colours;
    ground_and_paths(level, colours);
    walls(level, colours);
    platform(level, colours);
    portico(level, colours);
    sculpture(level, colours);
    props(level, colours);
    garden(level, colours);
    lights_and_spawn(level);
    return std::move(level.builder());
}

} // namespace ink::levelgen
