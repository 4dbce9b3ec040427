#include "lightlab/camera.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <random>

namespace lightlab {
namespace {

using test::matNear;
using test::rows4;
using test::vecNear;

Camera tiltedCamera() {
  Camera c;
  c.eye = {3, 4, 10};
  c.target = {0.5f, -1, 0};
  c.up = {0, 1, 0};
  c.fovyDeg = 45;
  c.nearPlane = 0.5f;
  c.farPlane = 50;
  return c;
}

// The contract: the slides' setPerspective/lookAt are GLM's perspective and
// lookAt, right-handed with OpenGL clip space.
TEST(Camera, ViewMatrixIsGlmLookAt) {
  for (const Camera& c : {Camera{}, tiltedCamera()}) {
    EXPECT_TRUE(matNear(viewMatrix(c), glm::lookAt(c.eye, c.target, c.up), 0.0f));
  }
}

TEST(Camera, ProjectionMatrixIsGlmPerspective) {
  for (const Camera& c : {Camera{}, tiltedCamera()}) {
    for (const float aspect : {1.0f, 16.0f / 9.0f, 0.5f}) {
      EXPECT_TRUE(matNear(projectionMatrix(c, aspect),
                          glm::perspective(glm::radians(c.fovyDeg), aspect, c.nearPlane, c.farPlane), 0.0f));
    }
  }
}

// The same matrices written out, so the test does not only compare GLM with
// itself. setPerspective(90°, 2, 1, 3): f = 1/tan(45°) = 1,
//   [f/aspect 0 0 0; 0 f 0 0; 0 0 −(far+near)/(far−near) −2·far·near/(far−near); 0 0 −1 0]
//   = [0.5 0 0 0; 0 1 0 0; 0 0 −2 −3; 0 0 −1 0]
TEST(Camera, ProjectionMatrixMatchesSetPerspective) {
  Camera c;
  c.fovyDeg = 90;
  c.nearPlane = 1;
  c.farPlane = 3;
  EXPECT_TRUE(matNear(projectionMatrix(c, 2.0f),
                      rows4({0.5f, 0, 0, 0,  //
                             0, 1, 0, 0,     //
                             0, 0, -2, -3,   //
                             0, 0, -1, 0}),
                      1e-6f));
}

// lookAt((0,0,5), origin, +y) moves the world by −5 along z and turns nothing:
//   [1 0 0 0; 0 1 0 0; 0 0 1 −5; 0 0 0 1]
// and in general the eye goes to the origin and the target onto −z.
TEST(Camera, ViewMatrixPutsEyeAtOriginLookingDownMinusZ) {
  Camera c;
  c.eye = {0, 0, 5};
  c.target = {0, 0, 0};
  EXPECT_TRUE(matNear(viewMatrix(c), rows4({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, -5, 0, 0, 0, 1}), 1e-6f));

  const Camera t = tiltedCamera();
  const glm::mat4 v = viewMatrix(t);
  EXPECT_TRUE(vecNear(glm::vec3(v * glm::vec4(t.eye, 1)), glm::vec3(0.0f), 1e-5f));
  const glm::vec3 target(v * glm::vec4(t.target, 1));
  EXPECT_NEAR(target.x, 0.0f, 1e-5f);
  EXPECT_NEAR(target.y, 0.0f, 1e-5f);
  EXPECT_NEAR(target.z, -glm::length(t.target - t.eye), 1e-4f);
}

// Distance from point p to the line through the ray.
float distanceToRay(const Ray& ray, const glm::vec3& p) {
  const glm::vec3 op = p - ray.origin;
  return glm::length(op - glm::dot(op, ray.direction) * ray.direction);
}

TEST(Camera, RayThroughProjectedPixelPassesThroughThePoint) {
  const Camera c = tiltedCamera();
  const Viewport vp{640, 360};
  std::mt19937 rng(5u);
  std::uniform_real_distribution<float> coord(-3.0f, 3.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 world(coord(rng), coord(rng), coord(rng));
    const glm::vec3 window = project(c, vp, world);
    const Ray ray = rayThroughPixel(c, vp, {window.x, window.y});
    EXPECT_TRUE(vecNear(ray.origin, c.eye, 0.0f));
    EXPECT_NEAR(glm::length(ray.direction), 1.0f, 1e-6f);
    EXPECT_GT(glm::dot(world - ray.origin, ray.direction), 0.0f);  // in front, not behind
    EXPECT_LT(distanceToRay(ray, world), 1e-4f * glm::length(world - c.eye)) << glm::to_string(world);
  }
}

// The viewport's centre looks at the target; y grows downwards, so a point
// above the target lands in the upper half (smaller y), and x to the right.
TEST(Camera, WindowCoordinatesAreYDownFromTopLeft) {
  Camera c;
  c.eye = {0, 0, 10};
  c.target = {0, 0, 0};
  const Viewport vp{200, 100};
  const Ray centre = rayThroughPixel(c, vp, {100, 50});
  EXPECT_TRUE(vecNear(centre.direction, {0, 0, -1}, 1e-6f));
  const glm::vec3 above = project(c, vp, {0, 1, 0});
  EXPECT_NEAR(above.x, 100.0f, 1e-3f);
  EXPECT_LT(above.y, 50.0f);
  const glm::vec3 right = project(c, vp, {1, 0, 0});
  EXPECT_GT(right.x, 100.0f);
  EXPECT_NEAR(right.y, 50.0f, 1e-3f);
  // The top edge of the viewport is at fovy/2 above the axis.
  const Ray top = rayThroughPixel(c, vp, {100, 0});
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(top.direction, glm::vec3(0, 0, -1)))), 15.0f, 1e-3f);
  EXPECT_GT(top.direction.y, 0.0f);
}

TEST(Camera, ProjectUnprojectRoundTrip) {
  const Camera c = tiltedCamera();
  const Viewport vp{800, 600};
  std::mt19937 rng(11u);
  std::uniform_real_distribution<float> x(0.0f, 800.0f), y(0.0f, 600.0f), depth(0.0f, 0.99f);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 window(x(rng), y(rng), depth(rng));
    const glm::vec3 world = unproject(c, vp, {window.x, window.y}, window.z);
    const glm::vec3 back = project(c, vp, world);
    EXPECT_NEAR(back.x, window.x, 2e-2f);
    EXPECT_NEAR(back.y, window.y, 2e-2f);
    EXPECT_NEAR(back.z, window.z, 1e-4f);
  }
  // And from the world side.
  std::uniform_real_distribution<float> coord(-3.0f, 3.0f);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 world(coord(rng), coord(rng), coord(rng));
    const glm::vec3 window = project(c, vp, world);
    EXPECT_TRUE(vecNear(unproject(c, vp, {window.x, window.y}, window.z), world, 1e-3f));
  }
}

// Depth 0 is the near plane, 1 the far plane.
TEST(Camera, UnprojectDepthZeroAndOneAreNearAndFarPlanes) {
  Camera c;
  c.eye = {0, 0, 10};
  c.target = {0, 0, 0};
  c.nearPlane = 2;
  c.farPlane = 20;
  const Viewport vp{64, 64};
  EXPECT_TRUE(vecNear(unproject(c, vp, {32, 32}, 0.0f), {0, 0, 8}, 1e-4f));
  EXPECT_TRUE(vecNear(unproject(c, vp, {32, 32}, 1.0f), {0, 0, -10}, 1e-3f));
}

void expectBoxInView(const Camera& c, const Viewport& vp, const Aabb& box) {
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p((corner & 1) ? box.max.x : box.min.x, (corner & 2) ? box.max.y : box.min.y,
                      (corner & 4) ? box.max.z : box.min.z);
    const glm::vec3 w = project(c, vp, p);
    SCOPED_TRACE("corner " + glm::to_string(p) + " at " + glm::to_string(w));
    EXPECT_GE(w.x, 0.0f);
    EXPECT_LE(w.x, static_cast<float>(vp.width));
    EXPECT_GE(w.y, 0.0f);
    EXPECT_LE(w.y, static_cast<float>(vp.height));
    EXPECT_GT(w.z, 0.0f);
    EXPECT_LT(w.z, 1.0f);
  }
}

TEST(Camera, FramedOnPutsTinyAndHugeBoxesInView) {
  struct Case {
    glm::vec3 centre;
    float size;
  };
  for (const Case box : {Case{{0.3f, -0.2f, 0.1f}, 0.01f}, Case{{0, 0, 0}, 0.01f}, Case{{100, 50, -30}, 500.0f},
                         Case{{0, 0, 0}, 500.0f}}) {
    for (const Viewport vp : {Viewport{800, 600}, Viewport{300, 900}, Viewport{1920, 200}}) {
      for (const Camera& start : {Camera{}, tiltedCamera()}) {
        SCOPED_TRACE("size " + std::to_string(box.size) + ", viewport " + std::to_string(vp.width) + "x" +
                     std::to_string(vp.height));
        Aabb bounds;
        bounds.include(box.centre - glm::vec3(0.5f * box.size));
        bounds.include(box.centre + glm::vec3(0.5f * box.size));
        const Camera framed = framedOn(start, bounds, vp.aspect());
        EXPECT_TRUE(vecNear(framed.target, box.centre, 1e-4f * (1.0f + glm::length(box.centre))));
        // Same view direction as before.
        EXPECT_TRUE(
            vecNear(glm::normalize(framed.target - framed.eye), glm::normalize(start.target - start.eye), 1e-4f));
        EXPECT_GT(framed.nearPlane, 0.0f);
        EXPECT_GT(framed.farPlane, framed.nearPlane);
        EXPECT_FALSE(framed.frame);
        expectBoxInView(framed, vp, bounds);
      }
    }
  }
}

// A box that does not fit the start camera's view at all (far off to the
// side and behind the eye) is in view after framing.
TEST(Camera, FramedOnBringsBoxBehindTheEyeIntoView) {
  const Camera start;  // looks from (−7,2.5,6) towards the origin
  Aabb bounds;
  bounds.include(glm::vec3(-20, 10, 20));
  bounds.include(glm::vec3(-18, 13, 24));
  const Viewport vp{640, 480};
  ASSERT_LT(glm::dot(bounds.centre() - start.eye, start.target - start.eye), 0.0f);  // behind the eye
  expectBoxInView(framedOn(start, bounds, vp.aspect()), vp, bounds);
}

TEST(Camera, FramedOnEmptyBoxLeavesCameraAlone) {
  const Camera c = tiltedCamera();
  EXPECT_EQ(framedOn(c, Aabb{}, 1.5f), c);
}

TEST(Aabb, TransformedCoversAllCorners) {
  Aabb box;
  box.include(glm::vec3(-1));
  box.include(glm::vec3(1));
  const glm::mat4 m = glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), glm::vec3(0, 0, 1));
  const Aabb t = box.transformed(m);
  const float r = std::sqrt(2.0f);
  EXPECT_TRUE(vecNear(t.min, {-r, -r, -1}, 1e-5f));
  EXPECT_TRUE(vecNear(t.max, {r, r, 1}, 1e-5f));
  EXPECT_TRUE(Aabb{}.empty());
  EXPECT_TRUE(Aabb{}.transformed(m).empty());
}

}  // namespace
}  // namespace lightlab
