// The PR2 is described once, as URDF; the MJCF used for simulation is generated from it. Forward kinematics of
// the URDF (computed here from urdfdom's model) and of the MJCF (MuJoCo) must agree at random configurations.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <sstream>

#include "core/random.h"
#include "env/mujoco/mjcf_model.h"
#include "env/mujoco/urdf_to_mjcf.h"
#include "tests/test_helpers.h"

namespace rummage {
namespace {

const std::string kUrdf = testing::SourcePath("models/robots/pr2/pr2.urdf");
const std::string kExtras = testing::SourcePath("models/robots/pr2/pr2_mjcf.json");

Eigen::Isometry3d ToEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
  return t;
}

// World pose of every link for joint values q, by walking the URDF tree.
void UrdfForwardKinematics(const urdf::ModelInterface& model, const urdf::LinkConstSharedPtr& link,
                           const Eigen::Isometry3d& pose, const std::map<std::string, double>& q,
                           std::map<std::string, Eigen::Isometry3d>* out) {
  (*out)[link->name] = pose;
  for (const auto& joint : link->child_joints) {
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    const double value = q.count(joint->name) ? q.at(joint->name) : 0.0;
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
      motion.rotate(Eigen::AngleAxisd(value, axis.normalized()));
    } else if (joint->type == urdf::Joint::PRISMATIC) {
      motion.translate(value * axis);
    }
    UrdfForwardKinematics(model, model.getLink(joint->child_link_name),
                          pose * ToEigen(joint->parent_to_joint_origin_transform) * motion, q, out);
  }
}

TEST(UrdfToMjcfTest, ForwardKinematicsAgreeAtRandomConfigurations) {
  std::ifstream in(kUrdf);
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(text.str());
  ASSERT_TRUE(urdf_model);
  const MjModelPtr model = LoadMjcfString(UrdfToMjcf(kUrdf, kExtras), "pr2");
  const MjDataPtr data(mj_makeData(model.get()));
  EXPECT_EQ(mj_name2id(model.get(), mjOBJ_CAMERA, "head_camera"), 0);
  Rng rng(1);
  for (int trial = 0; trial < 25; ++trial) {
    std::map<std::string, double> q;
    mj_resetData(model.get(), data.get());
    for (int j = 0; j < model->njnt; ++j) {
      const std::string name = mj_id2name(model.get(), mjOBJ_JOINT, j);
      const bool limited = model->jnt_limited[j] != 0;
      const double lo = limited ? model->jnt_range[2 * j] : -3.0, hi = limited ? model->jnt_range[2 * j + 1] : 3.0;
      const double value = lo + (hi - lo) * rng.Uniform();
      data->qpos[model->jnt_qposadr[j]] = value;
      q[name] = value;
    }
    mj_kinematics(model.get(), data.get());
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.translate(Eigen::Vector3d(q["base_x"], q["base_y"], 0.0));
    base.rotate(Eigen::AngleAxisd(q["base_yaw"], Eigen::Vector3d::UnitZ()));
    std::map<std::string, Eigen::Isometry3d> poses;
    UrdfForwardKinematics(*urdf_model, urdf_model->getRoot(), base, q, &poses);
    for (const auto& [link, pose] : poses) {
      const int body = mj_name2id(model.get(), mjOBJ_BODY, link.c_str());
      ASSERT_GE(body, 0) << link;
      const Eigen::Vector3d p(data->xpos[3 * body], data->xpos[3 * body + 1], data->xpos[3 * body + 2]);
      const Eigen::Quaterniond r(data->xquat[4 * body], data->xquat[4 * body + 1], data->xquat[4 * body + 2],
                                 data->xquat[4 * body + 3]);
      EXPECT_LT((p - pose.translation()).norm(), 1e-9) << link << " at trial " << trial;
      EXPECT_LT(r.angularDistance(Eigen::Quaterniond(pose.rotation())), 1e-9) << link << " at trial " << trial;
    }
  }
}

TEST(UrdfToMjcfTest, MatchesThePublishedPr2Geometry) {
  const MjModelPtr model = LoadMjcfString(UrdfToMjcf(kUrdf, kExtras), "pr2");
  const MjDataPtr data(mj_makeData(model.get()));
  mj_kinematics(model.get(), data.get());
  // At zero joints (torso down): shoulder-lift axis at about (0.05, +-0.188, 0.79), tool frame at (0.95, +-0.188, 0.79).
  for (const auto& [body, expected] : std::vector<std::pair<std::string, Eigen::Vector3d>>{
           {"l_shoulder_lift_link", {0.05, 0.188, 0.79}}, {"r_shoulder_lift_link", {0.05, -0.188, 0.79}},
           {"l_gripper_tool_frame", {0.95, 0.188, 0.79}}, {"r_gripper_tool_frame", {0.95, -0.188, 0.79}}}) {
    const int id = mj_name2id(model.get(), mjOBJ_BODY, body.c_str());
    ASSERT_GE(id, 0) << body;
    EXPECT_LT((Eigen::Vector3d(data->xpos[3 * id], data->xpos[3 * id + 1], data->xpos[3 * id + 2]) - expected).norm(), 0.01)
        << body;
  }
  // Two 7-DoF arms, torso, head pan/tilt, four fingers, three base joints; one position actuator each.
  EXPECT_EQ(model->njnt, 2 * 7 + 1 + 2 + 4 + 3);
  EXPECT_EQ(model->nu, model->njnt);
}

TEST(UrdfToMjcfTest, BadInputNamesTheFileAndField) {
  const std::string broken = testing::WriteTempFile("broken.urdf", "<robot name='x'><link name='a'/><joint name='j' type='revolute'>");
  testing::ExpectInputError([&] { UrdfToMjcf(broken, kExtras); }, {broken, "robot: urdfdom: Error reading Element value"});
  const std::string bad_extras = testing::WriteTempFile("extras.json", R"({"camera": {"name": "c", "link": "nose",
      "horizontal_fov_deg": 57, "width": 640, "height": 480}})");
  testing::ExpectInputError([&] { UrdfToMjcf(kUrdf, bad_extras); }, {kUrdf, "camera.link", "nose"});
  testing::ExpectInputError([&] { UrdfToMjcf("/no/robot.urdf", kExtras); }, {"/no/robot.urdf", "cannot open"});
}

// Inputs the fuzzers found (tests/fuzz/regressions/): each must be a clear error, and, under the asan preset, must
// not read out of bounds (this one made TinyXML, urdfdom's parser, read past the end of a truncated tag).
TEST(UrdfToMjcfTest, FuzzerFindingsAreCleanErrors) {
  const std::string truncated = testing::SourcePath("tests/fuzz/regressions/urdf-truncated-tag.urdf");
  testing::ExpectInputError([&] { UrdfToMjcf(truncated, kExtras); }, {truncated, "robot", "urdfdom"});
  // Joints that do not form a tree made urdfdom leak its model (a cycle of shared_ptrs): refused before it parses.
  const std::string own_parent = testing::SourcePath("tests/fuzz/regressions/urdf-joint-own-parent.urdf");
  testing::ExpectInputError([&] { UrdfToMjcf(own_parent, kExtras); }, {own_parent, "joint j", "'a' is also its parent"});
  const std::string loop = testing::SourcePath("tests/fuzz/regressions/urdf-joint-loop.urdf");
  testing::ExpectInputError([&] { UrdfToMjcf(loop, kExtras); }, {loop, "joint cb", "'b' is already the child of joint ab"});
  const std::string cycle = testing::WriteTempFile("cycle.urdf", R"(<robot name="r"><link name="a"/><link name="b"/>
      <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
      <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)");
  testing::ExpectInputError([&] { UrdfToMjcf(cycle, kExtras); }, {cycle, "joint", "the joints form a loop"});
  // The loop is named by a link on it, not by the link the walk started from.
  const std::string into_loop = testing::WriteTempFile("into-loop.urdf", R"(<robot name="r"><link name="a_leaf"/>
      <link name="m"/><link name="n"/>
      <joint name="leaf" type="fixed"><parent link="m"/><child link="a_leaf"/></joint>
      <joint name="mn" type="fixed"><parent link="m"/><child link="n"/></joint>
      <joint name="nm" type="fixed"><parent link="n"/><child link="m"/></joint></robot>)");
  testing::ExpectInputError([&] { UrdfToMjcf(into_loop, kExtras); }, {into_loop, "joint nm", "loop through link 'm'"});
  // Joints without names are named by their place in the file; more joints than links allowed is refused.
  const std::string unnamed = testing::WriteTempFile("unnamed.urdf", R"(<robot name="r"><link name="a"/>
      <joint type="fixed"><parent link="a"/><child link="a"/></joint></robot>)");
  testing::ExpectInputError([&] { UrdfToMjcf(unnamed, kExtras); }, {unnamed, "joint #1", "also its parent"});
  std::string many = "<robot name='r'><link name='a'/>";
  for (size_t j = 0; j <= kMaxUrdfLinks; ++j) many += "<joint name='j" + std::to_string(j) + "' type='fixed'/>";
  const std::string many_joints = testing::WriteTempFile("many-joints.urdf", many + "</robot>");
  testing::ExpectInputError([&] { UrdfToMjcf(many_joints, kExtras); }, {many_joints, "robot", "more than 500 joints"});
}

}  // namespace
}  // namespace rummage
