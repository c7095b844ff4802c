#include "env/mujoco/perception.h"

#include <cmath>

namespace rummage {

std::vector<GeomDetection> DetectGeoms(const Frame& frame, int min_pixels) {
  std::vector<int> counts;  // by geom id
  for (const int32_t id : frame.segmentation) {
    if (id < 0) continue;
    if (static_cast<size_t>(id) >= counts.size()) counts.resize(static_cast<size_t>(id) + 1, 0);
    ++counts[static_cast<size_t>(id)];
  }
  std::vector<GeomDetection> detections;
  for (size_t geom = 0; geom < counts.size(); ++geom) {
    if (counts[geom] > 0 && counts[geom] >= min_pixels) detections.push_back({static_cast<int>(geom), counts[geom]});
  }
  return detections;
}

Eigen::Vector3d CameraPosition(const mjData* data, int camera) {
  return Eigen::Vector3d(data->cam_xpos[3 * camera], data->cam_xpos[3 * camera + 1], data->cam_xpos[3 * camera + 2]);
}

std::vector<Eigen::Vector3d> DepthToWorldPoints(const Frame& frame, const mjModel* model, const mjData* data,
                                                int camera, int stride) {
  const double fovy = model->cam_fovy[camera] * M_PI / 180.0;
  const double focal = 0.5 * frame.height / std::tan(0.5 * fovy);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(data->cam_xmat + 9 * camera);
  const Eigen::Vector3d origin = CameraPosition(data, camera);
  std::vector<Eigen::Vector3d> points;
  for (int row = 0; row < frame.height; row += stride) {
    for (int col = 0; col < frame.width; col += stride) {
      const double z = frame.depth[static_cast<size_t>(row) * frame.width + col];
      // Camera frame: x right, y up, looking along -z; row 0 is the top of the image.
      const Eigen::Vector3d in_camera((col + 0.5 - 0.5 * frame.width) / focal * z,
                                      -(row + 0.5 - 0.5 * frame.height) / focal * z, -z);
      points.push_back(origin + rotation * in_camera);
    }
  }
  return points;
}

}  // namespace rummage
