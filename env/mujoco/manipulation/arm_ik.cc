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

// The tool body's 6 x n Jacobian over the arm's joints (mj_comPos must have run).
Eigen::Matrix<double, 6, Eigen::Dynamic> ToolJacobian(const mjModel* m, const mjData* d, const ArmInModel& arm, int body,
                                                      std::vector<mjtNum>& jacp, std::vector<mjtNum>& jacr) {
  const int n = arm.chain.dof();
  mj_jacBody(m, d, jacp.data(), jacr.data(), body);
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, n);
  for (int c = 0; c < n; ++c) {
    const int dof = arm.dof[static_cast<size_t>(c)];
    for (int r = 0; r < 3; ++r) {
      j(r, c) = jacp[static_cast<size_t>(r * m->nv + dof)];
      j(r + 3, c) = jacr[static_cast<size_t>(r * m->nv + dof)];
    }
  }
  return j;
}

// Damped least squares: J^T (J J^T + lambda^2 I)^-1 e.
Eigen::VectorXd DlsStep(const Eigen::Matrix<double, 6, Eigen::Dynamic>& j, const Eigen::Matrix<double, 6, 1>& e, double damping) {
  const Eigen::Matrix<double, 6, 6> jjt = j * j.transpose() + damping * damping * Eigen::Matrix<double, 6, 6>::Identity();
  return j.transpose() * jjt.ldlt().solve(e);
}

// From q at the goal pose (refused by accept): slides through the pose's null space raising the body, keeping the
// pose, until accept takes it. true with q the accepted configuration.
bool SlideUp(const mjModel* m, mjData* d, const ArmInModel& arm, const ToolPose& goal, const IkSettings& settings,
             const std::function<bool(const Eigen::VectorXd&)>& accept, Eigen::VectorXd& q, std::vector<mjtNum>& jacp,
             std::vector<mjtNum>& jacr) {
  const int n = arm.chain.dof();
  for (int it = 0; it < settings.slide_iterations; ++it) {
    arm.Set(d, q);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> j = ToolJacobian(m, d, arm, arm.tool_body, jacp, jacr);
    const Eigen::Matrix<double, 6, Eigen::Dynamic> raise = ToolJacobian(m, d, arm, settings.raise_body, jacp, jacr);
    // Null-space projector of the tool's pose: I - J+ J, with the damped pseudo-inverse.
    const Eigen::Matrix<double, 6, 6> jjt = j * j.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::MatrixXd null = Eigen::MatrixXd::Identity(n, n) - j.transpose() * jjt.ldlt().solve(j);
    Eigen::VectorXd up = null * raise.row(2).transpose();  // the gradient of the body's height, within the null space
    const double largest = up.cwiseAbs().maxCoeff();
    if (largest < 1e-6) return false;  // no room to move without moving the tool
    up *= settings.slide_step / largest;
    q = arm.chain.Clamp(q + up);
    // Back onto the pose (the null space is only tangent to it).
    for (int fix = 0; fix < 3; ++fix) {
      arm.Set(d, q);
      mj_kinematics(m, d);
      mj_comPos(m, d);
      const Eigen::Matrix<double, 6, 1> e = PoseError(d, arm, goal);
      if (e.head<3>().norm() <= settings.position_tolerance && e.tail<3>().norm() <= settings.angle_tolerance) break;
      q = arm.chain.Clamp(q + DlsStep(ToolJacobian(m, d, arm, arm.tool_body, jacp, jacr), e, settings.damping));
    }
    arm.Set(d, q);
    mj_kinematics(m, d);
    const Eigen::Matrix<double, 6, 1> e = PoseError(d, arm, goal);
    if (e.head<3>().norm() > settings.position_tolerance || e.tail<3>().norm() > settings.angle_tolerance) continue;
    if (accept(q)) return true;
  }
  return false;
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
          return {true, q, pe, ae, best.refused};
        }
        ++best.refused;
        if (settings.raise_body >= 0 && SlideUp(m, d, arm, goal, settings, accept, q, jacp, jacr)) {
          arm.Set(d, q);
          mj_kinematics(m, d);
          const Eigen::Matrix<double, 6, 1> at = PoseError(d, arm, goal);
          return {true, q, at.head<3>().norm(), at.tail<3>().norm(), best.refused};
        }
        break;  // a solution the caller refuses: the next seed
      }
      if (pe + ae < best.position_error + best.angle_error) best = {false, q, pe, ae, best.refused};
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
      Eigen::VectorXd step = DlsStep(ToolJacobian(m, d, arm, arm.tool_body, jacp, jacr), e, settings.damping);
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
