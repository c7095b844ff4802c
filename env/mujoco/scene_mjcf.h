// MJCF text for a domain (the same description the shelf world uses): cupboards with high sides and a front
// opening, standing in a row, holding the domain's objects (each instantiated from its object-library asset), a side
// table where removed objects are put down, and one camera looking into each cupboard.
//
// Container frames: container c's interior starts at its corner and extends along the frame's +x (width), +y (depth,
// away from the opening at y = 0) and +z (ContainerFrame). Two arrangements:
// - kRow: cupboards side by side along world +x, every opening facing -y, so a frame is its corner's translation
//   only. With one shelf per unit every container is a cupboard of its own, its interior floor at
//   kInteriorFloorHeight; with k > 1, consecutive containers are stacked k high into shelf units (the bottom shelf's
//   floor at kShelfUnitFloorHeight, each shelf centred over the one below), so the robot looks into some from above
//   and into others from below.
// - kRing: up to four cupboards around the world origin, their openings ring_radius from it and facing it, in the
//   order N (at +y), S, E (at +x), W, as in the paper's PR2 demonstration (Fig. 7): a robot at the origin looks into
//   each by turning. The side table stays where it is for a row, in the south-west corner, clear of all four.
// Bodies and geoms are named object_<id>, cupboards cupboard_<c>, cameras look_<c>.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.h"
#include "env/domain.h"
#include "env/mujoco/container_frame.h"
#include "env/mujoco/object_library.h"

namespace rummage {

constexpr double kInteriorFloorHeight = 1.30;  // wall cupboards at about the PR2's eye level (1.46 m)
constexpr double kShelfUnitFloorHeight = 0.70;
constexpr double kWallThickness = 0.02;
constexpr double kCupboardGap = 0.30;          // between neighbouring cupboards
constexpr double kClearance = 0.001;           // objects' geoms are this much narrower than their domain boxes
// The side table: its top's height and the corner of its slot grid (slots kSlotPitch apart, kTableColumns across,
// kTableRows deep; removals beyond that many go on the floor behind it).
constexpr double kTableHeight = 0.75;
constexpr double kSlotPitch = 0.35;
constexpr int kTableColumns = 10, kTableRows = 6;
constexpr double kFirstSlotX = -1.0, kFirstSlotY = -1.5;

enum class SceneArrangement { kRow, kRing };
constexpr EnumName<SceneArrangement> kSceneArrangementNames[] = {{SceneArrangement::kRow, "row"},
                                                                 {SceneArrangement::kRing, "ring"}};
const char* SceneArrangementName(SceneArrangement arrangement);  // "row", "ring"
bool ParseSceneArrangement(const std::string& name, SceneArrangement* arrangement);
constexpr int kMaxRingContainers = 4;

struct SceneLayout {
  std::vector<ContainerFrame> frames;  // by container
  std::vector<double> base_heights;  // where each cupboard's plinth starts: the floor, or the top of the shelf below
};

struct LayoutOptions {
  SceneArrangement arrangement = SceneArrangement::kRow;
  int shelves_per_unit = 1;   // >= 1; kRing: 1
  // The lowest interior floor of every unit (metres); 0 = kInteriorFloorHeight for cupboards, kShelfUnitFloorHeight
  // for shelf units.
  double floor_height = 0.0;
  double ring_radius = 1.2;   // kRing: metres from the origin to each opening
};

// Throws InputError("scene layout", field, ...) for a ring of more than kMaxRingContainers containers, of shelf
// units, or whose cupboards would overlap.
SceneLayout LayoutScene(const Domain& domain, const LayoutOptions& options = {});

// Where the k-th removed object is put down (centre of its footprint, on the table top or the floor).
Eigen::Vector3d SideTableSlot(int k);

// MuJoCo 2.2's preallocated physics memory (the MJCF's <size>): constraint rows, contacts, stack (in numbers).
// mj_makeData sizes an mjData from the model's fields as they are when it is called.
struct SceneSizes {
  size_t njmax = 0, nconmax = 0, nstack = 0;
};

struct SceneOptions {
  int offscreen_width = 640, offscreen_height = 480;  // sizes the offscreen buffer
  // UrdfToMjcf's output, or empty: adds the robot's bodies and actuators, its geoms kept out of collisions (it is
  // placed kinematically).
  std::string robot_mjcf;
  LayoutOptions layout;      // see LayoutScene
  int max_contacts = 0;      // MuJoCo's contact buffer (nconmax); 0 = sized by the number of objects
  // Written into <size>; empty: PhysicsSizes (what the scene's physics needs).
  std::optional<SceneSizes> sizes;
};

// What stepping the scene needs: constraint rows and stack as measured on the suites' scenes (scene_mjcf.cc),
// contacts as options.max_contacts says.
SceneSizes PhysicsSizes(const Domain& domain, const SceneOptions& options);
// Enough to compile the scene and to pose and render it, but not to step it: MuJoCo's compiler makes an mjData of
// the <size> it reads, and clearing a physics-sized one (njmax^2 numbers) costs more than the rest of compiling.
SceneSizes CompileSizes(const Domain& domain, const SceneOptions& options);

// Objects are their library assets scaled by a common factor so that their footprints are kClearance narrower than
// their domain boxes (neighbours standing side by side then do not start in contact, which would push them
// apart), turned by 90 degrees about z when the domain box is; the mass is the asset's and the inertia the asset's
// scaled with the size (by the factor squared).
std::string DomainToMjcf(const Domain& domain, const ObjectLibrary& objects, const SceneOptions& options = {});
// The scene's robot alone (options.robot_mjcf, which must not be empty), with the scene's compiler settings, so its
// bodies compile as in DomainToMjcf's scene: their kinematics are the scene's to the last bit, at a fraction of the
// cost (the arm's IK, ArmManipulator). Sized to compile and pose, not to step.
std::string RobotKinematicsMjcf(const SceneOptions& options);

}  // namespace rummage
