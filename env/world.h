// The World interface every backend implements (the geometric shelf simulator now, the MuJoCo world later).
// Conventions of the benchmark suites users know: Step(action) returns the observation, its cost, whether it
// succeeded, whether the episode is done (the domain's target type has been reported) and a free-form info record;
// a failed precondition is an error the policy sees, never a crash.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/box.h"
#include "inference/container.h"

namespace rummage {

struct ObjectSighting {
  int object = -1;     // world-wide object id
  int type = -1;       // catalog index as reported (perfect recognition, as in the paper, unless a world adds noise)
  int container = -1;
  Box3 box;            // in the container frame
};

struct FreeSpaceSighting {
  int container = -1;
  Box3 box;            // observed empty, container frame
};

struct PointCloudSighting {
  int container = -1;
  std::vector<Eigen::Vector3d> points;  // container frame
  Eigen::Vector3d origin;               // sensor position, container frame
  double max_range = 5.0;
};

struct Observation {
  std::vector<ObjectSighting> objects;     // newly seen
  std::vector<FreeSpaceSighting> free_space;  // newly seen to be free
  std::vector<PointCloudSighting> clouds;  // raw sensor data, for rendering worlds
};

struct Action {
  enum class Kind { kLook, kRemove };
  Kind kind = Kind::kLook;
  int container = -1;  // kLook
  int object = -1;     // kRemove
  static Action Look(int container) { return {Kind::kLook, container, -1}; }
  static Action Remove(int object) { return {Kind::kRemove, -1, object}; }
};

struct StepResult {
  bool ok = true;
  std::string error;  // why the action was refused (ok == false); the world is unchanged then
  Observation observation;
  double cost = 0.0;
  bool done = false;     // this step reported an object of the domain's target type
  // World-specific measurements: the shelf world gives new_objects; the MuJoCo world visible_objects,
  // missed_detections, sim_time (s) and, for removals, disturbance_m (see mujoco_world.h).
  nlohmann::json info = nlohmann::json::object();
};

// Whether an observation reports an object of the given type (what StepResult::done says for the target).
inline bool ReportsType(const Observation& observation, int type) {
  for (const ObjectSighting& s : observation.objects) {
    if (s.type == type) return true;
  }
  return false;
}

class World {
 public:
  virtual ~World() = default;
  virtual int num_containers() const = 0;
  virtual const ContainerGeometry& container(int c) const = 0;
  virtual StepResult Step(const Action& action) = 0;
  // The cost Step would charge for this action (so cost-aware policies can plan with the real costs).
  virtual double ActionCost(const Action& action) const = 0;
  // Seen objects of container c that can be taken out now: visible and with nothing in front of them.
  virtual std::vector<int> RemovableObjects(int container) const = 0;
};

}  // namespace rummage
