// The video's clock: episode time, and which frames are due. A frame is due every 1/fps of episode time. Physics
// frames move the clock by the simulated time they cover (never backwards: MuJoCo resets its time when the physics
// diverges); a look or the end moves it by how long it is shown.
#pragma once

#include <algorithm>
#include <cstdint>

namespace rummage {

class FrameClock {
 public:
  explicit FrameClock(int fps) : fps_(fps) {}

  // The episode starts with the simulation at sim_time (its physics frames are measured from there).
  void Start(double sim_time) { last_sim_time_ = sim_time; }
  void Advance(double seconds) { time_ += seconds; }
  // A physics frame at sim_time: the clock moves by the simulated time since the last one.
  void SimulatedTo(double sim_time) {
    Advance(std::max(0.0, sim_time - last_sim_time_));
    last_sim_time_ = sim_time;
  }
  // Whether the frame after `written` frames is due by now.
  bool Due(int64_t written) const { return static_cast<double>(written) <= time_ * fps_ + 1e-6; }
  double time() const { return time_; }

 private:
  int fps_;
  double time_ = 0.0, last_sim_time_ = 0.0;
};

}  // namespace rummage
