// Where a video's two cameras look while an object is taken out. Looks keep their views (the head camera as the
// look posed it, the overview of the whole row); during a removal:
// - the head view turns, from the head camera's position, to the object and the hand reaching for it, as a real
//   PR2's head tracks its hand. Only the video's view turns: the world's head joints stay where the look put them,
//   so a filmed trial's records are those of an unfilmed one.
// - the overview stands beside the cupboard's opening, on the side of the moving hand, the opening and the arm
//   reaching into it in view. It is placed once per removal (when the hand starts to move) and stays put.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "benchmark/video/video_scene.h"

namespace rummage {

// The point the head view aims at: the object, and the midpoint of the object and the hand once the hand is within
// 0.3 m of it (blending in from 0.6 m, so the view does not jump); the hand once the object has been put down
// outside its cupboard, more than 0.3 m from the hand.
Eigen::Vector3d HeadAim(const RemovalFocus& focus);

// A free camera at `eye` looking at `at` (MuJoCo's free cameras take a look-at point, distance and angles).
mjvCamera FreeCameraFrom(const mjModel* model, const Eigen::Vector3d& eye, const Eigen::Vector3d& at);

// The head view: from focus.eye (which must be set) towards HeadAim(focus).
mjvCamera HeadTowardsHand(const mjModel* model, const RemovalFocus& focus);

// The overview: from in front of the opening and 55 degrees to the side of the moving hand (the robot's right
// without a hand), 25 degrees above, aimed a little in front of the opening's centre, far enough back for the
// cupboard's depth and the reach in front of it to fill a view of the given aspect (width / height).
mjvCamera BesideOpening(const mjModel* model, const RemovalFocus& focus, double aspect);

}  // namespace rummage
