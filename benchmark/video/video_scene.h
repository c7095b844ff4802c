// What an episode video shows: a MuJoCo model and its state, and which camera looks into each container. Two
// sources: a MuJoCo world's own scene (its physics frames drive the video), and a kinematic replay of a world
// without physics (the shelf simulator), whose domain is instantiated as the same MuJoCo scene and whose removals
// are animated here, so a paper-suite trial can be watched too.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>

#include <mujoco/mujoco.h>

#include "env/domain.h"
#include "env/mujoco/container_frame.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/mujoco_world.h"
#include "env/mujoco/object_library.h"
#include "env/world.h"

namespace rummage {

// What the cameras aim at while an object is taken out (removal_cameras.h), in world coordinates as the scene
// stands now.
struct RemovalFocus {
  Eigen::Vector3d object = Eigen::Vector3d::Zero();  // the object's centre
  bool object_inside = true;                         // that centre inside its cupboard's interior
  std::optional<Eigen::Vector3d> hand;               // the tool frame of the hand that moves, when one does
  std::optional<Eigen::Vector3d> eye;                // the robot's head camera, when a robot looks
  ContainerFrame frame;                              // of the object's cupboard
  Eigen::Vector3d interior = Eigen::Vector3d::Zero();  // that cupboard's interior: width, depth, height
};

class VideoScene {
 public:
  virtual ~VideoScene() = default;
  virtual const mjModel* model() const = 0;
  virtual const mjData* data() const = 0;
  // The camera that shows container c (model camera id).
  virtual int ViewCamera(int container) const = 0;
  // While object `object` (a domain object id) is being taken out; none: the cameras stay as they are.
  virtual std::optional<RemovalFocus> FocusOn(int object) const {
    (void)object;
    return std::nullopt;
  }
  // After the world carried out an action. A replay animates it here, calling advance(frame_dt) after each
  // animation frame's state is set; a simulated world already showed its motion through physics frames.
  virtual void Replay(const Action& action, const StepResult& result, double frame_dt,
                      const std::function<void(double)>& advance) {
    (void)action, (void)result, (void)frame_dt, (void)advance;
  }
};

// The MuJoCo world as it simulates (read only: the video never changes the world).
class MujocoWorldScene final : public VideoScene {
 public:
  explicit MujocoWorldScene(const MujocoWorld& world) : world_(world) {}
  const mjModel* model() const override { return world_.model(); }
  const mjData* data() const override { return world_.data(); }
  int ViewCamera(int container) const override { return world_.ViewCamera(container); }
  std::optional<RemovalFocus> FocusOn(int object) const override;

 private:
  const MujocoWorld& world_;
};

// A domain as the MuJoCo world would build it (fixed cameras, no robot), never simulated: a removal slides the
// object out of its opening at the MuJoCo world's scripted speeds and puts it on the side table.
class KinematicReplayScene final : public VideoScene {
 public:
  // The domain and library must outlive the scene. width x height sizes the model's offscreen buffer.
  KinematicReplayScene(const Domain& domain, const ObjectLibrary& objects, int width, int height);
  const mjModel* model() const override { return model_.get(); }
  const mjData* data() const override { return data_.get(); }
  int ViewCamera(int container) const override;
  std::optional<RemovalFocus> FocusOn(int object) const override;  // no robot: neither a hand nor an eye
  void Replay(const Action& action, const StepResult& result, double frame_dt,
              const std::function<void(double)>& advance) override;

 private:
  const Domain& domain_;
  SceneLayout layout_;
  MjModelPtr model_;
  MjDataPtr data_;
  std::vector<int> qpos_of_object_;
  int removed_ = 0;
};

// The scene a world is filmed in: a MuJoCo world's own, otherwise a kinematic replay of its domain (objects is then
// required; width x height is the video's size). The world, domain and objects must outlive the scene.
std::unique_ptr<VideoScene> SceneToFilm(World& world, const Domain& domain, const ObjectLibrary* objects, int width,
                                        int height);

}  // namespace rummage
