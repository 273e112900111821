#include <ink/core/check.hpp>
#include <ink/core/log.hpp>
#include <ink/render/camera.hpp>
#include <ink/render/renderer.hpp>
#include <ink/render/style_system.hpp>

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace ink::render {
namespace {

// Bounding sphere of a mesh's box under a world matrix.
struct Sphere {
    glm::vec3 centre;
    float radius;
};

Sphere world_sphere(const MeshInfo& mesh, const glm::mat4& world) {
    const glm::vec3 c =
        glm::vec3(world * glm::vec4((mesh.bounds_min + mesh.bounds_max) * 0.5f, 1.0f));
    const float scale =
        std::max({glm::length(glm::vec3(world[0])), glm::length(glm::vec3(world[1])),
                  glm::length(glm::vec3(world[2]))});
    return {c, glm::length(mesh.bounds_max - mesh.bounds_min) * 0.5f * scale};
}

// Gribb-Hartmann planes of a view-projection (Vulkan depth 0..1).
std::array<glm::vec4, 6> frustum_planes(const glm::mat4& vp) {
    const glm::vec4 r0(vp[0][0], vp[1][0], vp[2][0], vp[3][0]);
    const glm::vec4 r1(vp[0][1], vp[1][1], vp[2][1], vp[3][1]);
    const glm::vec4 r2(vp[0][2], vp[1][2], vp[2][2], vp[3][2]);
    const glm::vec4 r3(vp[0][3], vp[1][3], vp[2][3], vp[3][3]);
    std::array<glm::vec4, 6> p = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r2, r3 - r2};
    for (glm::vec4& plane : p) {
        plane /= glm::length(glm::vec3(plane));
    }
    return p;
}

bool outside(const std::array<glm::vec4, 6>& planes, const Sphere& s, bool infinite_far) {
    for (std::size_t i = 0; i < planes.size(); ++i) {
        if (infinite_far && i == 5) {
            continue;
        }
        if (glm::dot(glm::vec3(planes[i]), s.centre) + planes[i].w < -s.radius) {
            return true;
        }
    }
    return false;
}

ObjectData object_data(const scene::Outline* outline, const MaterialInfo& material,
                       const MeshInfo& mesh, const glm::mat4& world, std::uint32_t id) {
    ObjectData o;
    o.model = world;
    o.normal_matrix = glm::inverseTranspose(world);
    o.base_color = material.data.base_color;
    o.emissive = glm::vec4(material.data.emissive, material.data.unlit ? 1.0f : 0.0f);
    std::uint32_t outline_flags = 0;
    if (outline != nullptr && outline->enabled && outline->width > 0.0f) {
        o.outline = glm::vec4(outline->color, outline->width);
        outline_flags |= outline->method == scene::OutlineMethod::Edges ? 0u : OUTLINE_HULL;
        outline_flags |= outline->method == scene::OutlineMethod::Hull ? 0u : OUTLINE_EDGES;
        outline_flags |= outline->unit == scene::OutlineUnit::World ? OUTLINE_WORLD : 0u;
    }
    const scene::MaterialData& m = material.data;
    o.uv_transform = {m.uv_offset.x, m.uv_offset.y, m.uv_scale.x, m.uv_scale.y};
    std::uint32_t flags = 0;
    if (material.has_texture && mesh.has_uv) {
        flags |= OBJECT_HAS_TEXTURE;
    }
    if (mesh.has_uv) {
        flags |= OBJECT_HAS_UV;
    }
    std::uint32_t cutoff = 0;
    std::memcpy(&cutoff, &m.alpha_cutoff, sizeof(cutoff));
    o.ids = {id, flags, cutoff, outline_flags};
    return o;
}

} // namespace

GeometryTexel geometry_texel(const std::uint8_t* bytes, std::size_t index) {
    std::uint32_t words[2];
    std::memcpy(words, bytes + index * sizeof(words), sizeof(words));
    GeometryTexel t;
    t.id = words[0];
    // frame.glsl's ink_oct_decode.
    const auto byte = [](std::uint32_t v) { return static_cast<std::int8_t>(v & 0xffu); };
    const glm::vec2 e =
        glm::clamp(glm::vec2(byte(words[1] >> 16), byte(words[1] >> 24)) / 127.0f, -1.0f, 1.0f);
    glm::vec3 n(e, 1.0f - std::abs(e.x) - std::abs(e.y));
    const float fold = std::max(-n.z, 0.0f);
    n.x += n.x >= 0.0f ? -fold : fold;
    n.y += n.y >= 0.0f ? -fold : fold;
    t.normal = n == glm::vec3(0.0f) ? n : glm::normalize(n);
    const std::uint32_t depth_bits = words[1] << 16;
    std::memcpy(&t.depth, &depth_bits, sizeof(t.depth));
    return t;
}

DrawConstants draw_constants(const ObjectData& object, std::uint32_t index) {
    DrawConstants c;
    c.model = object.model;
    c.base_color = object.base_color;
    c.emissive = object.emissive;
    c.uv_transform = object.uv_transform;
    c.id = id_target_value(index, object.ids.w);
    std::memcpy(&c.alpha_cutoff, &object.ids.z, sizeof(c.alpha_cutoff));
    c.style = glm::vec2(object.style[0]);
    return c;
}

PipelineKey object_key_flags(const MaterialInfo& material, const MeshInfo& mesh,
                             const glm::mat4& world) {
    PipelineKey key;
    key.pass = static_cast<std::uint8_t>(PassKind::Scene);
    if (material.data.double_sided) {
        key.flags |= KEY_DOUBLE_SIDED;
    }
    if (material.data.alpha_mode == scene::AlphaMode::Blend) {
        key.flags |= KEY_ALPHA_BLEND;
    } else if (material.data.alpha_mode == scene::AlphaMode::Mask) {
        key.flags |= KEY_ALPHA_MASK;
    }
    if (material.has_texture && mesh.has_uv) {
        key.flags |= KEY_TEXTURED;
    }
    if (material.data.unlit) {
        key.flags |= KEY_UNLIT;
    }
    // Any non-zero emission: without the flag the shaders read it as zero (surface_varyings).
    if (glm::any(glm::notEqual(material.data.emissive, glm::vec3(0.0f)))) {
        key.flags |= KEY_EMISSIVE;
    }
    // A mirroring transform turns counter-clockwise triangles clockwise on screen.
    if (glm::determinant(glm::mat3(world)) < 0.0f) {
        key.flags |= KEY_FRONT_CLOCKWISE;
    }
    // Styles that lay textures on surfaces choose other coordinates for such meshes.
    if (!mesh.has_uv) {
        key.flags |= KEY_NO_UV;
    }
    return key;
}

std::uint32_t light_layout(std::span<const GpuLight> lights) {
    // Bits 0-3: count + 1 (0 is LIGHTS_ANY); 4-19: two bits of type per light; 20: some light
    // has a specular colour; 21-28: which ones; 29: some light has a range.
    const std::size_t count = std::min(lights.size(), static_cast<std::size_t>(MAX_LIGHTS));
    std::uint32_t layout = static_cast<std::uint32_t>(count) + 1u;
    std::uint32_t specular = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const auto bit = static_cast<std::uint32_t>(i);
        const auto type = static_cast<std::uint32_t>(lights[i].position.w) & 3u;
        layout |= type << (4u + 2u * bit);
        if (glm::any(glm::notEqual(glm::vec3(lights[i].specular), glm::vec3(0)))) {
            specular |= 1u << bit;
        }
        if (lights[i].specular.w > 0.0f) { // lighting.glsl: a range of 0 (or less) is unlimited
            layout |= 1u << 29;
        }
    }
    return specular != 0 ? layout | (1u << 20) | (specular << 21) : layout;
}

GpuLight to_gpu_light(const scene::Light& light, const glm::mat4& world) {
    GpuLight g;
    const glm::vec3 position(world[3]);
    const glm::vec3 forward = glm::normalize(-glm::vec3(world[2]));
    g.position = glm::vec4(position, static_cast<float>(light.type));
    g.direction = glm::vec4(forward, std::cos(light.outer_cone));
    g.diffuse = glm::vec4(light.diffuse, light.falloff_k);
    g.specular = glm::vec4(light.specular, light.range);
    g.ambient = glm::vec4(light.ambient, std::cos(light.inner_cone));
    return g;
}

std::vector<GpuLight> default_lights(const glm::vec3& lo, const glm::vec3& hi, float falloff_k) {
    const glm::vec3 centre = (lo + hi) * 0.5f;
    const float radius = std::max(glm::length(hi - lo) * 0.5f, 1e-3f);
    GpuLight key;
    key.position = glm::vec4(centre + glm::vec3(-2.5f, 3.0f, 3.5f) * radius, 1.0f);
    key.diffuse = glm::vec4(0.95f, 0.92f, 0.85f, falloff_k);
    key.specular = glm::vec4(0.5f, 0.5f, 0.5f, 0.0f);
    key.ambient = glm::vec4(0.04f, 0.04f, 0.05f, 1.0f);
    GpuLight fill;
    fill.position = glm::vec4(0.0f, 0.0f, 0.0f, 0.0f);
    fill.direction = glm::vec4(glm::normalize(glm::vec3(0.6f, -0.2f, -0.5f)), 0.0f);
    fill.diffuse = glm::vec4(0.12f, 0.13f, 0.16f, falloff_k);
    fill.ambient = glm::vec4(0.02f, 0.02f, 0.02f, 1.0f);
    return {key, fill};
}

namespace {

// The frame's lights: the scene's Light entities (at most MAX_LIGHTS), else default_lights().
std::vector<GpuLight> scene_lights(const ecs::World& world, const glm::vec3& lo,
                                   const glm::vec3& hi, float falloff_k) {
    std::vector<GpuLight> lights;
    world.view<const scene::Light, const scene::WorldTransform>().each(
        [&](const scene::Light& light, const scene::WorldTransform& wt) {
            if (lights.size() < static_cast<std::size_t>(MAX_LIGHTS)) {
                lights.push_back(to_gpu_light(light, wt.matrix));
            }
        });
    if (lights.empty()) {
        lights = default_lights(lo, hi, falloff_k);
    }
    return lights;
}

} // namespace

std::vector<PipelineKey> StyleSystem::prewarm_keys(const ecs::World& world) const {
    const StyleLibrary& styles = m_renderer.styles();
    // Pass and flags of every object, with each registered style's bits for that object.
    std::vector<PipelineKey> keys;
    const auto add = [&keys](const PipelineKey& k) {
        if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
            keys.push_back(k);
        }
    };
    std::vector<PipelineKey> flag_sets;
    world.view<const scene::WorldTransform, const scene::Renderable>().each(
        [&](ecs::Entity e, const scene::WorldTransform& wt, const scene::Renderable& r) {
            if (!r.mesh.valid()) {
                return;
            }
            const PipelineKey base = object_key_flags(m_renderer.material(r.material),
                                                      m_renderer.mesh(r.mesh), wt.matrix);
            if (std::find(flag_sets.begin(), flag_sets.end(), base) == flag_sets.end()) {
                flag_sets.push_back(base);
            }
            for (std::size_t s = 0; s < styles.size(); ++s) {
                PipelineKey k = base;
                k.style = static_cast<scene::StyleId>(s);
                k.style_bits = styles.find(k.style)->key_bits(world, e);
                add(k);
            }
        });
    if (flag_sets.empty()) {
        MeshInfo with_uv;
        with_uv.has_uv = true;
        flag_sets.push_back(object_key_flags(m_renderer.material(m_renderer.default_material()),
                                             with_uv, glm::mat4(1.0f)));
    }
    for (const PipelineKey& base : flag_sets) {
        for (std::size_t s = 0; s < styles.size(); ++s) {
            PipelineKey k = base;
            k.style = static_cast<scene::StyleId>(s);
            for (const std::uint32_t bits : styles.find(k.style)->prewarm_bits()) {
                k.style_bits = bits;
                add(k);
            }
        }
    }
    // Every target layout a frame may be planned with (and with the targets the app asks for).
    std::vector<std::uint8_t> layouts = m_renderer.scene_target_layouts();
    if (const FrameScene* frame = world.try_resource<FrameScene>();
        frame != nullptr && frame->extra_targets != 0) {
        const std::size_t n = layouts.size();
        for (std::size_t i = 0; i < n; ++i) {
            // As Renderer::plan_frame lays them out.
            const std::uint8_t with =
                geometry_layout(static_cast<std::uint8_t>(layouts[i] | frame->extra_targets));
            if (std::find(layouts.begin(), layouts.end(), with) == layouts.end()) {
                layouts.push_back(with);
            }
        }
    }
    // The layout's types and specular bit do not depend on the bounds default lights scale to.
    const std::uint32_t lights = light_layout(scene_lights(world, glm::vec3(-1), glm::vec3(1), 1));
    std::vector<PipelineKey> out;
    for (const std::uint8_t targets : layouts) {
        for (PipelineKey k : keys) {
            k.targets = targets;
            k.lights = lights;
            out.push_back(k);
        }
    }
    return out;
}

void StyleSystem::prepare(ecs::World& world) {
    prepare(world, world.resource<FrameScene>());
}

void StyleSystem::prepare(ecs::World& world, FrameScene& frame) {
    const Renderer& renderer = m_renderer;
    const StyleLibrary& styles = renderer.styles();
    frame.draws.clear();
    frame.lights.clear();
    frame.culled = 0;
    frame.error.reset();

    // Bounds first: they frame the view when there is no camera and scale default lights.
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    bool any = false;
    world.view<const scene::WorldTransform, const scene::Renderable>().each(
        [&](const scene::WorldTransform& wt, const scene::Renderable& r) {
            if (!r.visible || !r.mesh.valid()) {
                return;
            }
            const MeshInfo& mesh = renderer.mesh(r.mesh);
            for (int corner = 0; corner < 8; ++corner) {
                const glm::vec3 local((corner & 1) != 0 ? mesh.bounds_max.x : mesh.bounds_min.x,
                                      (corner & 2) != 0 ? mesh.bounds_max.y : mesh.bounds_min.y,
                                      (corner & 4) != 0 ? mesh.bounds_max.z : mesh.bounds_min.z);
                const glm::vec3 p = glm::vec3(wt.matrix * glm::vec4(local, 1.0f));
                lo = glm::min(lo, p);
                hi = glm::max(hi, p);
            }
            any = true;
        });
    if (!any) {
        lo = glm::vec3(-1.0f);
        hi = glm::vec3(1.0f);
    }
    frame.bounds_min = lo;
    frame.bounds_max = hi;

    frame.from_camera = false;
    world.view<const scene::Camera, const scene::WorldTransform>().each(
        [&](const scene::Camera& cam, const scene::WorldTransform& wt) {
            if (!frame.from_camera && cam.active) {
                frame.view = camera_view(cam, wt.matrix, frame.aspect);
                frame.from_camera = true;
            }
        });
    if (!frame.from_camera) {
        frame.view = frame_bounds(lo, hi, frame.aspect);
    }

    frame.lights = scene_lights(world, lo, hi, frame.default_falloff_k);
    const std::uint32_t lights = light_layout(frame.lights);

    const auto planes = frustum_planes(frame.view.proj * frame.view.view);
    const bool infinite_far = frame.view.proj[2][2] == -1.0f;
    world.view<const scene::WorldTransform, const scene::Renderable>().each(
        [&](ecs::Entity e, const scene::WorldTransform& wt, const scene::Renderable& r) {
            if (!r.visible || !r.mesh.valid()) {
                return;
            }
            const MeshInfo& mesh = renderer.mesh(r.mesh);
            const Sphere sphere = world_sphere(mesh, wt.matrix);
            if (outside(planes, sphere, infinite_far)) {
                ++frame.culled;
                return;
            }
            const scene::Style* style = world.try_get<scene::Style>(e);
            scene::StyleId id = style != nullptr ? style->id : scene::DEFAULT_STYLE;
            const StyleProgram* program = styles.find(id);
            if (program == nullptr) {
                if (!m_warned_unknown) {
                    log::warn("render", "style id {} is not registered; drawing with '{}'", id,
                              styles.name_of(scene::DEFAULT_STYLE));
                    m_warned_unknown = true;
                }
                id = scene::DEFAULT_STYLE;
                program = styles.find(id);
                if (program == nullptr) {
                    frame.error = error(ErrorKind::InvalidInput,
                                        "no style is registered (add a style plugin)");
                    return;
                }
            }
            const MaterialInfo& material = renderer.material(r.material);
            DrawItem item;
            item.key = object_key_flags(material, mesh, wt.matrix);
            item.key.lights = lights;
            item.key.style = id;
            item.key.style_bits = program->key_bits(world, e);
            item.mesh = r.mesh;
            item.material = r.material;
            item.depth = -(frame.view.view * glm::vec4(sphere.centre, 1.0f)).z;
            // Object ids start at 1 (0 is the background in the id target).
            ObjectData o = object_data(world.try_get<scene::Outline>(e), material, mesh, wt.matrix,
                                       e.index() + 1);
            program->write_object(world, e, o.style);
            item.object = frame.draws.add_object(o);
            frame.draws.items.push_back(item);
        });
    frame.draws.sort();
    if (!frame.error) {
        if (auto planned = m_renderer.plan_frame(frame, &world); !planned) {
            frame.error = planned.error();
        }
    }
}

} // namespace ink::render
