#pragma once
// A serial kinematic chain (revolute and prismatic joints, fixed joints folded into the transforms) and its
// forward kinematics. Built from a URDF by load_chain() (urdf.hpp); nothing here depends on urdfdom.

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

namespace artiplan::robot {

struct ChainJoint {
  enum class Type { revolute, continuous, prismatic };
  std::string name;
  Type type = Type::revolute;
  /// From the frame of the previous moving joint (after its motion), or the chain's base link for the first
  /// joint, to this joint's frame; fixed joints in between are folded in.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit vector in the joint frame
  double lower = 0;                                 ///< rad or m; -inf for a continuous joint
  double upper = 0;                                 ///< rad or m; +inf for a continuous joint
  double max_velocity = 0;  ///< rad/s or m/s from the URDF's <limit velocity>; 0 when none is given
  [[nodiscard]] bool limited() const { return type != Type::continuous; }
};

struct KinematicChain {
  std::string base_link;
  std::string tip_link;
  std::vector<ChainJoint> joints;
  /// From the last moving joint's frame to the tip link (fixed joints after the last moving joint).
  Eigen::Isometry3d tip_offset = Eigen::Isometry3d::Identity();

  [[nodiscard]] std::size_t dof() const { return joints.size(); }
  [[nodiscard]] std::vector<std::string> joint_names() const;
  /// Whether every value lies within its joint's limits (with `slack` of tolerance).
  [[nodiscard]] bool within_limits(const Eigen::VectorXd& q, double slack = 1e-9) const;
  /// q with every value clamped into its joint's limits.
  [[nodiscard]] Eigen::VectorXd clamped(const Eigen::VectorXd& q) const;
};

/// The tip link's pose in the base link's frame for joint values q (q.size() == dof()).
Eigen::Isometry3d forward_kinematics(const KinematicChain& chain, const Eigen::VectorXd& q);

/// The pose of the tip and the 6×dof geometric Jacobian in the base frame (rows: linear velocity, then
/// angular velocity), computed in one pass.
Eigen::Isometry3d forward_kinematics(const KinematicChain& chain, const Eigen::VectorXd& q,
                                     Eigen::Matrix<double, 6, Eigen::Dynamic>& jacobian);

/// The world position of every moving joint's frame origin (dof() entries) followed by the tip's position.
std::vector<Eigen::Vector3d> joint_positions(const KinematicChain& chain, const Eigen::VectorXd& q);

/// The pose of every moving joint's frame after its motion (the child link's frame; dof() entries) followed by
/// the tip's pose, in the base frame.
std::vector<Eigen::Isometry3d> link_frames(const KinematicChain& chain, const Eigen::VectorXd& q);

/// An upper bound on how far the tip can get from the first joint's origin: the sum of the fixed offsets
/// along the chain (plus prismatic travel). A target farther than this is out of reach for any q.
double reach_bound(const KinematicChain& chain);

}  // namespace artiplan::robot
