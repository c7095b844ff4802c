#include "env/motion/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rummage {

Trajectory::Trajectory(std::vector<Eigen::VectorXd> waypoints, const Eigen::VectorXd& max_velocity,
                       const Eigen::VectorXd& max_acceleration)
    : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) throw std::invalid_argument("Trajectory: no waypoints");
  const Eigen::Index n = max_velocity.size();
  if (max_acceleration.size() != n || !(max_velocity.array() > 0.0).all() || !(max_acceleration.array() > 0.0).all()) {
    throw std::invalid_argument("Trajectory: limits must be positive, one per joint");
  }
  for (const Eigen::VectorXd& w : waypoints_) {
    if (w.size() != n || !w.allFinite()) throw std::invalid_argument("Trajectory: waypoint of the wrong size or not finite");
  }
  start_times_.push_back(0.0);
  for (size_t k = 0; k + 1 < waypoints_.size(); ++k) {
    const Eigen::VectorXd delta = (waypoints_[k + 1] - waypoints_[k]).cwiseAbs();
    Segment seg;
    if (delta.maxCoeff() > 0.0) {
      // ds/dt <= v_i / |dq_i| and d2s/dt2 <= a_i / |dq_i| for every joint that moves.
      seg.speed = seg.acceleration = INFINITY;
      for (Eigen::Index i = 0; i < n; ++i) {
        if (delta[i] <= 0.0) continue;
        seg.speed = std::min(seg.speed, max_velocity[i] / delta[i]);
        seg.acceleration = std::min(seg.acceleration, max_acceleration[i] / delta[i]);
      }
      // Reaching full speed takes s = v^2 / (2a) twice; a segment shorter than that never cruises.
      if (seg.speed * seg.speed / seg.acceleration >= 1.0) {
        seg.speed = std::sqrt(seg.acceleration);  // the triangle's peak, s = 1/2 at the middle
        seg.accelerate = seg.speed / seg.acceleration;
        seg.cruise = 0.0;
      } else {
        seg.accelerate = seg.speed / seg.acceleration;
        seg.cruise = (1.0 - seg.speed * seg.accelerate) / seg.speed;
      }
    }
    segments_.push_back(seg);
    start_times_.push_back(start_times_.back() + 2.0 * seg.accelerate + seg.cruise);
  }
}

void Trajectory::Profile(size_t k, double tau, double* s, double* ds) const {
  const Segment& seg = segments_[k];
  const double ta = seg.accelerate, tc = seg.cruise, a = seg.acceleration, v = seg.speed;
  if (ta <= 0.0) {
    *s = 1.0;
    *ds = 0.0;
  } else if (tau < ta) {
    *s = 0.5 * a * tau * tau;
    *ds = a * tau;
  } else if (tau < ta + tc) {
    *s = 0.5 * a * ta * ta + v * (tau - ta);
    *ds = v;
  } else {
    const double left = std::max(0.0, 2.0 * ta + tc - tau);
    *s = 1.0 - 0.5 * a * left * left;
    *ds = a * left;
  }
}

size_t Trajectory::SegmentAt(double t) const {
  // The last segment whose start is at or before t.
  const auto it = std::upper_bound(start_times_.begin(), start_times_.end() - 1, t);
  return static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - start_times_.begin()) - 1));
}

Eigen::VectorXd Trajectory::Position(double t) const {
  if (segments_.empty() || t <= 0.0) return waypoints_.front();
  if (t >= duration()) return waypoints_.back();
  const size_t k = SegmentAt(t);
  double s, ds;
  Profile(k, t - start_times_[k], &s, &ds);
  return waypoints_[k] + s * (waypoints_[k + 1] - waypoints_[k]);
}

Eigen::VectorXd Trajectory::Velocity(double t) const {
  if (segments_.empty() || t <= 0.0 || t >= duration()) return Eigen::VectorXd::Zero(waypoints_.front().size());
  const size_t k = SegmentAt(t);
  double s, ds;
  Profile(k, t - start_times_[k], &s, &ds);
  return ds * (waypoints_[k + 1] - waypoints_[k]);
}

}  // namespace rummage
