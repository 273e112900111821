#pragma once
// Helpers shared by the scene tests.

#include <ink/scene/components.hpp>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace ink::scene::test {

/// Whether two matrices agree element-wise within `eps`.
inline ::testing::AssertionResult near(const glm::mat4& a, const glm::mat4& b, float eps = 1e-4f) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (std::abs(a[c][r] - b[c][r]) > eps) {
                return ::testing::AssertionFailure()
                       << "element [" << c << "][" << r << "]: " << a[c][r] << " vs " << b[c][r];
            }
        }
    }
    return ::testing::AssertionSuccess();
}

/// Whether two vectors agree component-wise within `eps`.
inline ::testing::AssertionResult near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-4f) {
    for (int i = 0; i < 3; ++i) {
        if (std::abs(a[i] - b[i]) > eps) {
            return ::testing::AssertionFailure()
                   << "component " << i << ": " << a[i] << " vs " << b[i];
        }
    }
    return ::testing::AssertionSuccess();
}

/// A Transform from translation, rotation about an axis (radians) and uniform scale.
inline Transform make_transform(glm::vec3 t, float angle = 0.0f, glm::vec3 axis = {0, 0, 1},
                                float s = 1.0f) {
    Transform x;
    x.translation = t;
    x.rotation = glm::angleAxis(angle, glm::normalize(axis));
    x.scale = glm::vec3(s);
    return x;
}

} // namespace ink::scene::test
