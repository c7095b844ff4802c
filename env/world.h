// The World interface every backend implements (the geometric shelf simulator and the MuJoCo world). Conventions of
// the benchmark suites users know (dm_control, Gymnasium): Reset(seed) rebuilds the whole state deterministically;
// Step(action) returns the observation, its cost, whether the world carried the action out and a typed StepInfo.
// A refused action is a result the policy sees, never a crash, and leaves the world unchanged.
//
// The world is physics only: what the robot is searching for and when the search is over is the task's business
// (env/search_task.h), as dm_control separates the task from the physics.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/box.h"
#include "core/enum_names.h"
#include "inference/container.h"

namespace rummage {

struct ObjectSighting {
  int object = -1;     // world-wide object id
  int type = -1;       // catalog index as reported (perfect recognition, as in the paper, unless a world adds noise)
  int container = -1;
  Box3 box;            // where the object stands now (container frame), as far as the sensor can tell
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
  // The boxes are poses a simulation settled (off the domain's grid by millimetres), not exact geometry: the belief
  // takes a box's cells by their centres (UnobservedSpace::BoxCells).
  bool posed_boxes = false;
};

struct Action {
  enum class Kind { kLook, kRemove };
  Kind kind = Kind::kLook;
  int container = -1;  // kLook
  int object = -1;     // kRemove
  static Action Look(int container) { return {Kind::kLook, container, -1}; }
  static Action Remove(int object) { return {Kind::kRemove, -1, object}; }
};

// Why a world refused an action.
enum class Refusal {
  kNone,
  kNoSuchContainer,
  kNoSuchObject,  // a negative id; any other id the searcher has not seen is kNotSeen, whether it exists or not
  kAlreadyRemoved,
  kNotSeen,   // the searcher cannot ask to move what it has not seen (nor learn by asking which ids exist)
  kBlocked,   // something in front of the object keeps it in place
  // An arm cannot take the object out (env/mujoco/manipulation/arm_manipulator.h plans arm removals).
  kNoIk,      // no grasp of it is both reachable and collision-free
  kNoPath,    // no collision-free path to a grasp within the planning time limit
  kDropped,       // the object was not where the grasp closed on it (pushed away on the approach)
  kArmCollision,  // executing the plan, the arm or what it held ran into the cupboards or the side table
};
// The arm's failures (what a world without an arm never refuses).
constexpr Refusal kArmFailures[] = {Refusal::kNoIk, Refusal::kNoPath, Refusal::kDropped, Refusal::kArmCollision};
bool IsArmFailure(Refusal refusal);
// The trial record's spellings.
constexpr EnumName<Refusal> kRefusalNames[] = {
    {Refusal::kNone, "none"},         {Refusal::kNoSuchContainer, "no_such_container"},
    {Refusal::kNoSuchObject, "no_such_object"}, {Refusal::kAlreadyRemoved, "already_removed"},
    {Refusal::kNotSeen, "not_seen"},  {Refusal::kBlocked, "blocked"},
    {Refusal::kNoIk, "no_ik"},        {Refusal::kNoPath, "no_path"},
    {Refusal::kDropped, "dropped"},   {Refusal::kArmCollision, "arm_collision"}};
const char* RefusalName(Refusal refusal);

// Everything the runner or a policy reads about a step, beyond the observation. Fields a world does not measure
// keep their defaults.
struct StepInfo {
  Refusal refusal = Refusal::kNone;
  std::string refusal_text;     // one line for people, "" when carried out
  int visible_objects = 0;      // objects of the looked-at container in view (detected or not)
  int missed_detections = 0;    // in view, not yet seen, missed by a noisy detector this time
  double sim_time = 0.0;        // simulated seconds since Reset (0 in worlds without time)
  double disturbance_m = 0.0;   // removals: the largest displacement of any object left in the containers
  double motion_s = 0.0;        // seconds the robot moved for this action (worlds with a robot that moves)
  double arm_planning_s = 0.0;  // wall-clock seconds of arm motion planning this step needed (0 if a plan was cached)
  // Physics warnings raised during this step, counted per kind (e.g. "contact_full", "bad_qacc"), and arm paths
  // whose planning the wall-clock guard cut short ("arm_planning_time_guard": the record then depends on the machine).
  std::map<std::string, int> physics_warnings;
  bool physics_unstable = false;  // the simulation diverged (and was reset by the engine): results are void
  // A world's own extras, recorded as they are (name -> value).
  std::map<std::string, double> extras;
};

struct StepResult {
  bool ok = true;  // false: refused (info.refusal says why); the world is unchanged then
  Observation observation;
  double cost = 0.0;
  StepInfo info;

  static StepResult Refused(Refusal refusal, std::string text) {
    StepResult result;
    result.ok = false;
    result.info.refusal = refusal;
    result.info.refusal_text = std::move(text);
    return result;
  }
};

// One simulated physics step, handed to frame listeners (video recorders) while a world simulates, e.g. during a
// removal, so that motion is visible and not only its end. What to draw is read from the world itself.
struct PhysicsFrame {
  double sim_time = 0.0;
};

class FrameListener {
 public:
  virtual ~FrameListener() = default;
  virtual void OnPhysicsFrame(const PhysicsFrame& frame) = 0;
};

class World {
 public:
  virtual ~World() = default;
  // Rebuilds the whole state (poses, what has been seen, any noise generator) deterministically from the seed.
  virtual void Reset(uint64_t seed) = 0;
  virtual int num_containers() const = 0;
  virtual const ContainerGeometry& container(int c) const = 0;
  virtual StepResult Step(const Action& action) = 0;
  // The cost Step would charge for this action (so cost-aware policies can plan with the real costs). The removal
  // of an object the searcher cannot ask to move (not seen, past the last id, negative, already removed) and a
  // look at no container cost infinity, all alike: the answer reveals nothing the searcher has not seen.
  virtual double ActionCost(const Action& action) const = 0;
  // Seen, not yet removed objects of container c with no *seen* object in front of them: what the searcher can
  // ask to take out. An unseen object may still be in the way, which Step then refuses (Refusal::kBlocked), as a
  // robot finds out when it tries.
  virtual std::vector<int> RemovableObjects(int container) const = 0;
  // The objects of container c that a look would show now, by the true ids and without detector noise; changes
  // nothing the searcher can observe. For set-up checks (is a target in view at the start?), never for policies.
  virtual std::vector<int> ObjectsInView(int container) = 0;
  // For ground-truth policies (the oracle plans with it): the objects of container c that a noise-free look would
  // show in the scene as it stands now, had the objects `removed` (of c) been taken out as well and nothing else
  // moved. nullopt from a world whose looks follow the front-layer model of core/front_view.h (the shelf world),
  // which ground-truth policies then apply themselves.
  virtual std::optional<std::vector<int>> ViewWithout(int container, const std::vector<int>& removed) const {
    (void)container, (void)removed;
    return std::nullopt;
  }
  // Where frames go while the world simulates (nullptr: nowhere). Worlds without physics never call it.
  virtual void SetFrameListener(FrameListener* listener) { (void)listener; }
};

}  // namespace rummage
