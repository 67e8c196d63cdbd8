// The references' camera rays (math/reference_camera.hpp) against the renderer's camera
// (math/camera.hpp), which they are built independently of: a point on the reference ray through
// a pixel, projected by projection * view_rotation as the GPU projects it, lands on that pixel.
// A wrong field of view, aspect, orientation or y direction in either breaks the agreement.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "math/camera.hpp"
#include "math/reference_camera.hpp"

namespace lambert {
namespace {

// The framebuffer position (pixels, y down) at which the renderer draws world point `w`.
glm::dvec2 project(const Camera& cam, Extent e, const glm::dvec3& w) {
    const glm::dvec4 clip = projection(cam, e.aspect()) * view_rotation(cam) * glm::dvec4(w - cam.eye, 1.0);
    return {(clip.x / clip.w + 1.0) * 0.5 * e.width, (clip.y / clip.w + 1.0) * 0.5 * e.height};
}

Camera cameras(int i) {
    Camera c;
    switch (i) {
        case 0: break;  // the default: on +Z looking at the origin
        case 1:
            c.eye = {0.3, 0.2, 3.0};
            c.fov_y_degrees = 30.0;
            break;
        case 2:
            c.eye = {-4.0, 2.5, -1.0};
            c.target = {0.5, -0.3, 0.2};
            c.up = {0.1, 1.0, 0.3};  // not orthogonal to the view direction
            c.fov_y_degrees = 70.0;
            break;
        default:
            c.eye = {1e6, -2e6, 5e5};
            c.target = {1e6 + 1.0, -2e6, 5e5 - 2.0};
            c.up = {0.0, 0.0, 1.0};
            c.fov_y_degrees = 10.0;
            break;
    }
    return c;
}

TEST(ReferenceCamera, RaysLandOnTheirPixelsThroughTheRenderersProjection) {
    for (const Extent e : {Extent{160, 120}, Extent{64, 200}, Extent{1920, 1080}})
        for (int i = 0; i < 4; ++i) {
            const Camera cam = cameras(i);
            for (const glm::dvec2 px : {glm::dvec2(0.5, 0.5), glm::dvec2(e.width - 0.5, 0.5), glm::dvec2(0.5, e.height - 0.5),
                                        glm::dvec2(e.width / 2.0, e.height / 2.0), glm::dvec2(e.width * 0.3, e.height * 0.85)}) {
                const Ray r = reference_ray(cam, e, px.x, px.y);
                EXPECT_NEAR(glm::length(r.direction), 1.0, 1e-12);
                EXPECT_EQ(r.origin, cam.eye);
                // A point between the planes (the far plane may be at infinity).
                const double dist = std::isfinite(cam.z_far) ? 0.5 * (cam.z_near + cam.z_far) : 10.0 * cam.z_near;
                const glm::dvec2 at = project(cam, e, r.origin + dist * r.direction);
                EXPECT_NEAR(at.x, px.x, 1e-6) << "camera " << i << ", " << e.width << "x" << e.height;
                EXPECT_NEAR(at.y, px.y, 1e-6) << "camera " << i << ", " << e.width << "x" << e.height;
            }
        }
}

// The reference on its own: the centre ray is the view direction, the top and bottom edge rays
// are fov_y / 2 from it and point up and down, the left and right ones follow the aspect.
TEST(ReferenceCamera, EdgeRaysMakeHalfTheFieldOfView) {
    Camera cam;
    cam.eye = {0.0, 0.0, 5.0};
    cam.fov_y_degrees = 40.0;
    const Extent e{200, 100};
    const Ray centre = reference_ray(cam, e, 100.0, 50.0);
    EXPECT_NEAR(centre.direction.z, -1.0, 1e-15);
    const double half = 20.0 * std::numbers::pi / 180.0;
    const Ray top = reference_ray(cam, e, 100.0, 0.0);
    EXPECT_NEAR(std::acos(-top.direction.z), half, 1e-12);
    EXPECT_GT(top.direction.y, 0.0);  // row 0 is the top of the image
    const Ray bottom = reference_ray(cam, e, 100.0, 100.0);
    EXPECT_LT(bottom.direction.y, 0.0);
    const Ray right = reference_ray(cam, e, 200.0, 50.0);
    EXPECT_NEAR(right.direction.x / -right.direction.z, 2.0 * std::tan(half), 1e-12);  // aspect 2
    EXPECT_GT(right.direction.x, 0.0);
}

}  // namespace
}  // namespace lambert
