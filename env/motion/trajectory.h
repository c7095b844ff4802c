// A joint path in time: the waypoints of a plan joined by straight joint-space segments, each run rest to rest
// with a trapezoidal (or, when short, triangular) speed profile along it. Along a segment every joint moves in
// proportion, so the profile's top speed and acceleration are the largest at which no joint exceeds its velocity
// limit (the URDF's) or the stated acceleration limit. Stopping at every waypoint is slower than blending through
// them, but it stays on the checked segments exactly and is within the limits by construction.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace rummage {

class Trajectory {
 public:
  Trajectory() = default;
  // waypoints: at least one, all of max_velocity's size; max_velocity and max_acceleration positive per joint.
  // Throws std::invalid_argument otherwise.
  Trajectory(std::vector<Eigen::VectorXd> waypoints, const Eigen::VectorXd& max_velocity,
             const Eigen::VectorXd& max_acceleration);

  double duration() const { return start_times_.empty() ? 0.0 : start_times_.back(); }
  // Position at time t (clamped into [0, duration]).
  Eigen::VectorXd Position(double t) const;
  // Velocity at time t (zero outside the trajectory and at every waypoint).
  Eigen::VectorXd Velocity(double t) const;
  const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }

 private:
  struct Segment {
    double speed = 0.0, acceleration = 0.0;  // of the path parameter s in [0, 1]
    double accelerate = 0.0, cruise = 0.0;   // durations: accelerate, cruise, decelerate (= accelerate)
  };
  // s and ds/dt at time tau into segment k.
  void Profile(size_t k, double tau, double* s, double* ds) const;
  size_t SegmentAt(double t) const;

  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<Segment> segments_;
  std::vector<double> start_times_;  // segments_.size() + 1 entries: when each segment starts, then the end
};

}  // namespace rummage
