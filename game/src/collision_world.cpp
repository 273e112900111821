#include "collision_world.hpp"

#include <algorithm>
#include <btBulletCollisionCommon.h>
#include <cmath>

namespace ink::game {
namespace {

btVector3 bt(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}

glm::vec3 to_glm(const btVector3& v) {
    return {v.x(), v.y(), v.z()};
}

// Bullet's capsule is centred on its origin and its height excludes the two caps.
btTransform capsule_at(const Capsule& c, const glm::vec3& feet) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(bt(feet + glm::vec3(0.0f, c.height * 0.5f, 0.0f)));
    return t;
}

// Collects penetrating contacts, each with the direction that takes `me` out.
struct ContactCollector final : btCollisionWorld::ContactResultCallback {
    const btCollisionObject* me = nullptr;
    std::vector<Contact> contacts;

    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int /*part_a*/,
                             int /*index_a*/, const btCollisionObjectWrapper* /*b*/, int /*part_b*/,
                             int /*index_b*/) override {
        const float distance = cp.getDistance();
        if (distance >= 0.0f) {
            return 0.0f;
        }
        // m_normalWorldOnB points from B towards A.
        glm::vec3 n = to_glm(cp.m_normalWorldOnB);
        if (a->getCollisionObject() != me) {
            n = -n;
        }
        const float length = glm::length(n);
        if (length > 1e-6f && std::isfinite(length)) {
            contacts.push_back({-distance, n / length});
        }
        return 0.0f;
    }
};

} // namespace

struct CollisionWorld::Bullet {
    std::vector<btVector3> vertices; // the mesh interface points into these two
    std::vector<int> indices;
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btCollisionWorld world{&dispatcher, &broadphase, &config};
    std::unique_ptr<btTriangleIndexVertexArray> mesh;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
    btCollisionObject level;
    bool has_level = false;

    ~Bullet() {
        if (has_level) {
            world.removeCollisionObject(&level);
        }
    }
};

CollisionWorld::CollisionWorld(std::vector<glm::vec3> vertices, std::vector<std::uint32_t> indices)
    : m_bullet(std::make_unique<Bullet>()) {
    Bullet& b = *m_bullet;
    b.vertices.reserve(vertices.size());
    for (const glm::vec3& v : vertices) {
        b.vertices.push_back(bt(v));
    }
    bool any = false;
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        const std::uint32_t t[3] = {indices[i], indices[i + 1], indices[i + 2]};
        if (t[0] >= vertices.size() || t[1] >= vertices.size() || t[2] >= vertices.size()) {
            continue;
        }
        const glm::vec3 n =
            glm::cross(vertices[t[1]] - vertices[t[0]], vertices[t[2]] - vertices[t[0]]);
        if (!(glm::dot(n, n) > 1e-14f)) {
            continue; // degenerate (or NaN): no surface to collide with
        }
        for (const std::uint32_t k : t) {
            b.indices.push_back(static_cast<int>(k));
            m_lo = any ? glm::min(m_lo, vertices[k]) : vertices[k];
            m_hi = any ? glm::max(m_hi, vertices[k]) : vertices[k];
            any = true;
        }
    }
    if (b.indices.empty()) {
        return; // an empty world: every sweep passes, nothing overlaps
    }
    b.mesh = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(b.indices.size() / 3), b.indices.data(), 3 * static_cast<int>(sizeof(int)),
        static_cast<int>(b.vertices.size()), b.vertices[0].m_floats,
        static_cast<int>(sizeof(btVector3)));
    b.shape = std::make_unique<btBvhTriangleMeshShape>(b.mesh.get(), true);
    b.level.setCollisionShape(b.shape.get());
    b.world.addCollisionObject(&b.level);
    b.has_level = true;
}

CollisionWorld::~CollisionWorld() = default;

std::size_t CollisionWorld::triangle_count() const {
    return m_bullet->indices.size() / 3;
}

SweepHit CollisionWorld::sweep(const Capsule& capsule, const glm::vec3& from,
                               const glm::vec3& to) const {
    SweepHit out;
    if (!m_bullet->has_level || from == to) {
        return out;
    }
    btCapsuleShape shape(capsule.radius, std::max(capsule.height - 2.0f * capsule.radius, 0.0f));
    const btTransform a = capsule_at(capsule, from);
    const btTransform b = capsule_at(capsule, to);
    btCollisionWorld::ClosestConvexResultCallback callback(a.getOrigin(), b.getOrigin());
    m_bullet->world.convexSweepTest(&shape, a, b, callback);
    if (!callback.hasHit()) {
        return out;
    }
    const glm::vec3 n = to_glm(callback.m_hitNormalWorld);
    const float length = glm::length(n);
    out.hit = true;
    out.fraction = std::clamp(callback.m_closestHitFraction, 0.0f, 1.0f);
    out.normal = length > 1e-6f ? n / length : glm::normalize(from - to);
    out.point = to_glm(callback.m_hitPointWorld);
    return out;
}

RayHit CollisionWorld::ray(const glm::vec3& from, const glm::vec3& to) const {
    RayHit out;
    if (!m_bullet->has_level || from == to) {
        return out;
    }
    btCollisionWorld::ClosestRayResultCallback callback(bt(from), bt(to));
    m_bullet->world.rayTest(bt(from), bt(to), callback);
    if (!callback.hasHit()) {
        return out;
    }
    const glm::vec3 n = to_glm(callback.m_hitNormalWorld);
    const float length = glm::length(n);
    if (!(length > 1e-6f)) {
        return out;
    }
    out.hit = true;
    out.fraction = std::clamp(callback.m_closestHitFraction, 0.0f, 1.0f);
    out.normal = n / length;
    return out;
}

std::vector<Contact> CollisionWorld::contacts(const Capsule& capsule, const glm::vec3& feet) const {
    if (!m_bullet->has_level) {
        return {};
    }
    btCapsuleShape shape(capsule.radius, std::max(capsule.height - 2.0f * capsule.radius, 0.0f));
    btCollisionObject probe;
    probe.setCollisionShape(&shape);
    probe.setWorldTransform(capsule_at(capsule, feet));
    ContactCollector collector;
    collector.me = &probe;
    m_bullet->world.contactTest(&probe, collector);
    std::sort(collector.contacts.begin(), collector.contacts.end(),
              [](const Contact& x, const Contact& y) { return x.depth > y.depth; });
    return collector.contacts;
}

} // namespace ink::game
