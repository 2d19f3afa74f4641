// The glyphs' unit meshes: closed (sphere, cone) or open-ended (tube),
// unit-sized, with outward unit normals, wound counter-clockwise outside.
#include "glyph_mesh.hpp"

#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "gl_context.hpp"

namespace telenano::viewer {
namespace {

// The vertices (x, y, z, nx, ny, nz) of a mesh, read back from its buffer.
std::vector<float> vertices(const GlyphMesh& m) {
  std::vector<float> v(static_cast<std::size_t>(m.count) * 6);
  glBindBuffer(GL_ARRAY_BUFFER, m.vertices.get());
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data());
  return v;
}

// Every triangle's face normal points the way its vertex normals do.
void expect_outward(const std::vector<float>& v, const char* what) {
  for (std::size_t t = 0; t + 18 <= v.size(); t += 18) {
    const Eigen::Vector3f a(v[t], v[t + 1], v[t + 2]), b(v[t + 6], v[t + 7], v[t + 8]),
        c(v[t + 12], v[t + 13], v[t + 14]);
    const Eigen::Vector3f n(v[t + 3] + v[t + 9] + v[t + 15], v[t + 4] + v[t + 10] + v[t + 16],
                            v[t + 5] + v[t + 11] + v[t + 17]);
    const Eigen::Vector3f face = (b - a).cross(c - a);
    if (face.norm() < 1e-9f) continue;  // the sphere's poles
    EXPECT_GT(face.dot(n), 0.0f) << what << " triangle " << t / 18;
  }
}

TEST(GlyphMesh, UnitShapesWithOutwardNormals) {
  TELENANO_REQUIRE_GL();
  const GlyphMesh sphere = make_sphere_mesh(), cone = make_cone_mesh(), tube = make_cylinder_mesh();
  EXPECT_EQ(sphere.count, 16 * 32 * 6);
  EXPECT_EQ(cone.count, 32 * 6);
  EXPECT_EQ(tube.count, 32 * 6);
  const std::vector<float> s = vertices(sphere), t = vertices(tube);
  for (std::size_t i = 0; i < s.size(); i += 6) {
    EXPECT_NEAR(Eigen::Vector3f(s[i], s[i + 1], s[i + 2]).norm(), 1.0f, 1e-5f);
  }
  for (std::size_t i = 0; i < t.size(); i += 6) {
    EXPECT_NEAR(Eigen::Vector2f(t[i], t[i + 1]).norm(), 1.0f, 1e-5f);
    EXPECT_TRUE(t[i + 2] == 0.0f || t[i + 2] == 1.0f);
    EXPECT_NEAR(Eigen::Vector3f(t[i + 3], t[i + 4], t[i + 5]).norm(), 1.0f, 1e-5f);
  }
  expect_outward(s, "sphere");
  expect_outward(vertices(cone), "cone");
  expect_outward(t, "tube");
}

}  // namespace
}  // namespace telenano::viewer
