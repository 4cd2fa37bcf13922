#include "artiplan/robot/chain.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace artiplan::robot {

namespace {

/// The motion of one joint at value `value`, in its own frame.
Eigen::Isometry3d joint_motion(const ChainJoint& joint, double value) {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (joint.type == ChainJoint::Type::prismatic)
    motion.translation() = joint.axis * value;
  else
    motion.linear() = Eigen::AngleAxisd(value, joint.axis).toRotationMatrix();
  return motion;
}

}  // namespace

std::vector<std::string> KinematicChain::joint_names() const {
  std::vector<std::string> names;
  names.reserve(joints.size());
  for (const ChainJoint& joint : joints) names.push_back(joint.name);
  return names;
}

bool KinematicChain::within_limits(const Eigen::VectorXd& q, double slack) const {
  if (static_cast<std::size_t>(q.size()) != joints.size()) return false;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    if (joints[i].limited() && (q[k] < joints[i].lower - slack || q[k] > joints[i].upper + slack)) return false;
  }
  return true;
}

Eigen::VectorXd KinematicChain::clamped(const Eigen::VectorXd& q) const {
  Eigen::VectorXd result = q;
  for (std::size_t i = 0; i < joints.size() && static_cast<Eigen::Index>(i) < q.size(); ++i)
    if (joints[i].limited())
      result[static_cast<Eigen::Index>(i)] =
          std::clamp(q[static_cast<Eigen::Index>(i)], joints[i].lower, joints[i].upper);
  return result;
}

Eigen::Isometry3d forward_kinematics(const KinematicChain& chain, const Eigen::VectorXd& q) {
  assert(static_cast<std::size_t>(q.size()) == chain.dof());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < chain.joints.size(); ++i)
    pose = pose * chain.joints[i].origin * joint_motion(chain.joints[i], q[static_cast<Eigen::Index>(i)]);
  return pose * chain.tip_offset;
}

Eigen::Isometry3d forward_kinematics(const KinematicChain& chain, const Eigen::VectorXd& q,
                                     Eigen::Matrix<double, 6, Eigen::Dynamic>& jacobian) {
  assert(static_cast<std::size_t>(q.size()) == chain.dof());
  const auto n = static_cast<Eigen::Index>(chain.dof());
  jacobian.resize(6, n);
  // First pass: each joint's axis and origin in the base frame; the tip position is needed for the
  // linear part, so the columns are finished in a second pass over the stored axes.
  Eigen::Matrix<double, 3, Eigen::Dynamic> axes(3, n);
  Eigen::Matrix<double, 3, Eigen::Dynamic> origins(3, n);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (Eigen::Index i = 0; i < n; ++i) {
    const ChainJoint& joint = chain.joints[static_cast<std::size_t>(i)];
    pose = pose * joint.origin;
    axes.col(i) = pose.linear() * joint.axis;
    origins.col(i) = pose.translation();
    pose = pose * joint_motion(joint, q[i]);
  }
  pose = pose * chain.tip_offset;
  const Eigen::Vector3d tip = pose.translation();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d axis = axes.col(i);
    if (chain.joints[static_cast<std::size_t>(i)].type == ChainJoint::Type::prismatic) {
      jacobian.col(i).head<3>() = axis;
      jacobian.col(i).tail<3>().setZero();
    } else {
      jacobian.col(i).head<3>() = axis.cross(tip - origins.col(i));
      jacobian.col(i).tail<3>() = axis;
    }
  }
  return pose;
}

std::vector<Eigen::Vector3d> joint_positions(const KinematicChain& chain, const Eigen::VectorXd& q) {
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(chain.dof() + 1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    pose = pose * chain.joints[i].origin;
    positions.push_back(pose.translation());
    pose = pose * joint_motion(chain.joints[i], q[static_cast<Eigen::Index>(i)]);
  }
  positions.push_back((pose * chain.tip_offset).translation());
  return positions;
}

std::vector<Eigen::Isometry3d> link_frames(const KinematicChain& chain, const Eigen::VectorXd& q) {
  assert(static_cast<std::size_t>(q.size()) == chain.dof());
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(chain.dof() + 1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    pose = pose * chain.joints[i].origin * joint_motion(chain.joints[i], q[static_cast<Eigen::Index>(i)]);
    frames.push_back(pose);
  }
  frames.push_back(pose * chain.tip_offset);
  return frames;
}

double reach_bound(const KinematicChain& chain) {
  double reach = 0;
  for (std::size_t i = 1; i < chain.joints.size(); ++i) reach += chain.joints[i].origin.translation().norm();
  for (const ChainJoint& joint : chain.joints)
    if (joint.type == ChainJoint::Type::prismatic) reach += std::max(std::abs(joint.lower), std::abs(joint.upper));
  return reach + chain.tip_offset.translation().norm();
}

}  // namespace artiplan::robot
