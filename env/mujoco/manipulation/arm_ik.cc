#include "env/mujoco/manipulation/arm_ik.h"

#include <cmath>

namespace rummage {
namespace {

// Position and rotation (axis * angle) error of the tool in d from goal, in the world frame.
Eigen::Matrix<double, 6, 1> PoseError(const mjData* d, const ArmInModel& arm, const ToolPose& goal) {
  const ToolPose now = ToolPoseIn(d, arm);
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = goal.position - now.position;
  const Eigen::AngleAxisd turn(goal.rotation * now.rotation.transpose());
  e.tail<3>() = turn.angle() * turn.axis();
  return e;
}

}  // namespace

ToolPose ToolPoseIn(const mjData* d, const ArmInModel& arm) {
  ToolPose pose;
  pose.position = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * arm.tool_body);
  pose.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * arm.tool_body);
  return pose;
}

IkResult SolveIk(const mjModel* m, mjData* d, const ArmInModel& arm, const ToolPose& goal,
                 const std::vector<Eigen::VectorXd>& seeds, const IkSettings& settings,
                 const std::function<bool(const Eigen::VectorXd&)>& accept) {
  const int n = arm.chain.dof();
  IkResult best;
  best.position_error = best.angle_error = INFINITY;
  std::vector<mjtNum> jacp(static_cast<size_t>(3 * m->nv)), jacr(static_cast<size_t>(3 * m->nv));
  for (const Eigen::VectorXd& seed : seeds) {
    Eigen::VectorXd q = arm.chain.Clamp(seed);
    double seed_best = INFINITY;
    int stalled = 0;
    for (int it = 0; it <= settings.iterations; ++it) {
      arm.Set(d, q);
      mj_kinematics(m, d);
      const Eigen::Matrix<double, 6, 1> e = PoseError(d, arm, goal);
      const double pe = e.head<3>().norm(), ae = e.tail<3>().norm();
      if (pe <= settings.position_tolerance && ae <= settings.angle_tolerance) {
        if (!accept || accept(q)) {
          arm.Set(d, q);
          return {true, q, pe, ae};
        }
        break;  // a solution the caller refuses: the next seed
      }
      if (pe + ae < best.position_error + best.angle_error) best = {false, q, pe, ae};
      if (it == settings.iterations) break;
      // A seed whose error stopped falling (against a joint limit, or at a local minimum) will not get there: the
      // next seed. Most of a failing removal plan's time was spent finishing such seeds.
      if (pe + ae < 0.99 * seed_best) {
        seed_best = pe + ae;
        stalled = 0;
      } else if (++stalled >= settings.stall_iterations) {
        break;
      }
      mj_comPos(m, d);  // the Jacobians read cdof
      mj_jacBody(m, d, jacp.data(), jacr.data(), arm.tool_body);
      Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, n);
      for (int c = 0; c < n; ++c) {
        const int dof = arm.dof[static_cast<size_t>(c)];
        for (int r = 0; r < 3; ++r) {
          j(r, c) = jacp[static_cast<size_t>(r * m->nv + dof)];
          j(r + 3, c) = jacr[static_cast<size_t>(r * m->nv + dof)];
        }
      }
      const double l2 = settings.damping * settings.damping;
      const Eigen::Matrix<double, 6, 6> jjt = j * j.transpose() + l2 * Eigen::Matrix<double, 6, 6>::Identity();
      Eigen::VectorXd step = j.transpose() * jjt.ldlt().solve(e);
      const double largest = step.cwiseAbs().maxCoeff();
      if (largest > settings.max_step) step *= settings.max_step / largest;
      q = arm.chain.Clamp(q + step);
    }
  }
  arm.Set(d, best.q.size() == n ? best.q : arm.Get(d));
  mj_kinematics(m, d);
  return best;
}

}  // namespace rummage
