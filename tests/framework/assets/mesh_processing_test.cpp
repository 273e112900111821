#include <ink/assets/mesh_processing.hpp>
#include <ink/test/gltf_writer.hpp>

#include <gtest/gtest.h>

#include <map>
#include <tuple>

namespace {

using namespace ink;
using namespace ink::assets;

scene::MeshData mesh_of(const std::vector<glm::vec3>& positions,
                        const std::vector<std::uint32_t>& indices) {
    scene::MeshData mesh;
    for (const glm::vec3& p : positions) {
        scene::Vertex v;
        v.position = p;
        v.normal = glm::vec3(0.0f); // must be overwritten
        mesh.vertices.push_back(v);
    }
    mesh.indices = indices;
    return mesh;
}

void expect_near(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps);
    EXPECT_NEAR(a.y, b.y, eps);
    EXPECT_NEAR(a.z, b.z, eps);
}

TEST(MeshProcessing, ListDropsPartialTriangle) {
    const std::vector<std::uint32_t> in = {0, 1, 2, 3, 4};
    EXPECT_EQ(to_triangle_list(in, TriangleMode::List), (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(MeshProcessing, StripAlternatesWinding) {
    const std::vector<std::uint32_t> in = {0, 1, 2, 3, 4};
    // glTF: {v_i, v_(i+1+i%2), v_(i+2-i%2)}
    EXPECT_EQ(to_triangle_list(in, TriangleMode::Strip),
              (std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2, 2, 3, 4}));
}

TEST(MeshProcessing, FanSharesFirstVertex) {
    const std::vector<std::uint32_t> in = {0, 1, 2, 3};
    // glTF: {v_(i+1), v_(i+2), v_0}
    EXPECT_EQ(to_triangle_list(in, TriangleMode::Fan),
              (std::vector<std::uint32_t>{1, 2, 0, 2, 3, 0}));
}

TEST(MeshProcessing, TooFewIndicesGiveNothing) {
    const std::vector<std::uint32_t> in = {0, 1};
    EXPECT_TRUE(to_triangle_list(in, TriangleMode::List).empty());
    EXPECT_TRUE(to_triangle_list(in, TriangleMode::Strip).empty());
    EXPECT_TRUE(to_triangle_list(in, TriangleMode::Fan).empty());
}

TEST(MeshProcessing, GeneratedNormalsAreFlatWhereVerticesAreSplit) {
    const fixtures::Cube cube = fixtures::split_cube();
    scene::MeshData mesh = mesh_of(cube.positions, cube.indices);
    generate_normals(mesh);
    for (std::size_t face = 0; face < 6; ++face) {
        const auto& a = mesh.vertices[face * 4];
        const glm::vec3 expected =
            glm::normalize(glm::cross(mesh.vertices[face * 4 + 1].position - a.position,
                                      mesh.vertices[face * 4 + 2].position - a.position));
        for (std::size_t k = 0; k < 4; ++k) {
            expect_near(mesh.vertices[face * 4 + k].normal, expected);
        }
    }
}

TEST(MeshProcessing, GeneratedNormalsAreSmoothWhereVerticesAreShared) {
    // An octahedron with its 6 vertices shared by all faces: by symmetry the angle-weighted
    // normal at each vertex points along the vertex position.
    const std::vector<glm::vec3> p = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                      {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    const std::vector<std::uint32_t> idx = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4,
                                            2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    scene::MeshData mesh = mesh_of(p, idx);
    generate_normals(mesh);
    for (const scene::Vertex& v : mesh.vertices) {
        expect_near(v.normal, v.position);
    }
}

TEST(MeshProcessing, AngleWeightingIgnoresHowAFaceIsTriangulated) {
    // A corner where one face is split into two triangles and the other is one: the angle
    // weights make both faces count equally (a plain average would lean to the split face).
    const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}};
    // Face z=0 (normal -z) as two triangles around vertex 0; face y=0 (normal -y) as one.
    const std::vector<std::uint32_t> idx = {0, 2, 1, 0, 3, 2, 0, 1, 4};
    scene::MeshData mesh = mesh_of(p, idx);
    generate_normals(mesh);
    expect_near(mesh.vertices[0].normal, glm::normalize(glm::vec3(0, -1, -1)));
}

TEST(MeshProcessing, OutlineNormalsOfACubeCornerAreEqual) {
    const fixtures::Cube cube = fixtures::split_cube();
    scene::MeshData mesh = mesh_of(cube.positions, cube.indices);
    generate_normals(mesh);
    compute_outline_normals(mesh);
    std::map<std::tuple<float, float, float>, std::vector<glm::vec3>> by_corner;
    for (const scene::Vertex& v : mesh.vertices) {
        by_corner[{v.position.x, v.position.y, v.position.z}].push_back(v.outline_normal);
    }
    ASSERT_EQ(by_corner.size(), 8u);
    for (const auto& [corner, normals] : by_corner) {
        ASSERT_EQ(normals.size(), 3u);
        const glm::vec3 diagonal = glm::normalize(
            glm::vec3(std::get<0>(corner), std::get<1>(corner), std::get<2>(corner)));
        for (const glm::vec3& n : normals) {
            expect_near(n, normals.front(), 0.0f); // exactly equal: no tearing of the hull
            expect_near(n, diagonal);
        }
    }
}

TEST(MeshProcessing, OutlineNormalFallsBackWhereFacesCancel) {
    // Two coincident triangles facing away from each other (a double-sided card).
    const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    scene::MeshData mesh = mesh_of(p, {0, 1, 2, 0, 2, 1});
    for (scene::Vertex& v : mesh.vertices) {
        v.normal = {0, 0, 1};
    }
    compute_outline_normals(mesh);
    for (const scene::Vertex& v : mesh.vertices) {
        expect_near(v.outline_normal, {0, 0, 1});
    }
}

TEST(MeshProcessing, BoundsAndReversedWinding) {
    scene::MeshData mesh = mesh_of({{-1, 2, 3}, {4, -5, 6}, {0, 0, -7}}, {0, 1, 2});
    compute_bounds(mesh);
    expect_near(mesh.bounds_min, {-1, -5, -7});
    expect_near(mesh.bounds_max, {4, 2, 6});
    reverse_winding(mesh);
    EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 2, 1}));
}

} // namespace
