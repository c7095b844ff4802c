// What the robot perceives in a rendered frame: which objects are visible (from segmentation, perfect recognition
// as in the paper) and the depth as a point cloud in the world frame.
#pragma once

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include <vector>

#include "env/mujoco/offscreen_renderer.h"

namespace rummage {

struct GeomDetection {
  int geom = -1;
  int pixels = 0;
};

// Geoms with at least min_pixels visible pixels, by geom id.
std::vector<GeomDetection> DetectGeoms(const Frame& frame, int min_pixels);

// Back-projects every `stride`-th pixel through camera `camera` (pinhole model with the camera's vertical field of
// view; MuJoCo cameras look down their -Z axis, +Y up) into world coordinates. Pixels that hit nothing give points
// on the far plane: inserted into an octree with a maximum range, their rays mark free space only.
std::vector<Eigen::Vector3d> DepthToWorldPoints(const Frame& frame, const mjModel* model, const mjData* data,
                                                int camera, int stride);

// The camera position in the world frame.
Eigen::Vector3d CameraPosition(const mjData* data, int camera);

}  // namespace rummage
