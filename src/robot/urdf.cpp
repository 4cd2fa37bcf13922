#include "artiplan/robot/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

namespace artiplan::robot {

struct RobotModel::Impl {
  std::string source;
  urdf::ModelInterfaceSharedPtr model;
};

namespace {

/// Collects urdfdom's console_bridge messages during one parse, so that they end up in our error message
/// instead of on stderr. console_bridge's handler is process-wide, hence the lock.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages_ += (messages_.empty() ? "" : "; ") + text;
  }
  [[nodiscard]] const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

std::mutex& parse_mutex() {
  static std::mutex mutex;
  return mutex;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  result.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return result;
}

std::string joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    default:
      return "unknown";
  }
}

}  // namespace

RobotModel RobotModel::from_string(const std::string& urdf_text, const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr model;
  std::string messages;
  {
    const std::lock_guard<std::mutex> lock(parse_mutex());
    CapturingOutput capture;
    console_bridge::useOutputHandler(&capture);
    model = urdf::parseURDF(urdf_text);
    console_bridge::restorePreviousOutputHandler();
    messages = capture.messages();
  }
  if (!model)
    throw RobotModelError(source_name + ": not a valid URDF" + (messages.empty() ? std::string() : ": " + messages));
  auto impl = std::make_shared<Impl>();
  impl->source = source_name;
  impl->model = std::move(model);
  return RobotModel(std::move(impl));
}

RobotModel RobotModel::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotModelError("cannot read URDF " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return from_string(text.str(), path);
}

const std::string& RobotModel::name() const {
  return impl_->model->getName();
}
const std::string& RobotModel::source() const {
  return impl_->source;
}
std::string RobotModel::root_link() const {
  return impl_->model->getRoot() ? impl_->model->getRoot()->name : "";
}
bool RobotModel::has_link(const std::string& link) const {
  return impl_->model->getLink(link) != nullptr;
}

std::vector<std::string> RobotModel::link_names() const {
  std::vector<std::string> names;
  for (const auto& [name, link] : impl_->model->links_) names.push_back(name);
  return names;
}

KinematicChain RobotModel::chain(const std::string& base_link, const std::string& tip_link) const {
  const urdf::ModelInterface& model = *impl_->model;
  const std::string where = impl_->source + ": ";
  for (const std::string* link : {&base_link, &tip_link})
    if (!model.getLink(*link)) throw RobotModelError(where + "no link named '" + *link + "'");

  // Walk up from the tip to the base, collecting the joints on the way (tip first).
  std::vector<urdf::JointConstSharedPtr> path;
  for (urdf::LinkConstSharedPtr link = model.getLink(tip_link); link->name != base_link;) {
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint)
      throw RobotModelError(where + "no chain from '" + base_link + "' to '" + tip_link + "': '" + base_link +
                            "' is not an ancestor of '" + tip_link + "'");
    path.push_back(joint);
    link = model.getLink(joint->parent_link_name);
    if (!link) throw RobotModelError(where + "joint '" + joint->name + "' has an unknown parent link");
  }

  KinematicChain chain;
  chain.base_link = base_link;
  chain.tip_link = tip_link;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms since the last moving joint
  for (auto it = path.rbegin(); it != path.rend(); ++it) {
    const urdf::Joint& joint = **it;
    pending = pending * to_isometry(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::FIXED) continue;
    if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS &&
        joint.type != urdf::Joint::PRISMATIC)
      throw RobotModelError(where + "joint '" + joint.name + "' on the chain is " + joint_type_name(joint.type) +
                            "; only revolute, continuous, prismatic and fixed joints are supported");
    if (joint.mimic)
      throw RobotModelError(where + "joint '" + joint.name + "' on the chain mimics '" + joint.mimic->joint_name +
                            "'; mimic joints are not supported in a chain");
    ChainJoint result;
    result.name = joint.name;
    result.type = joint.type == urdf::Joint::REVOLUTE     ? ChainJoint::Type::revolute
                  : joint.type == urdf::Joint::CONTINUOUS ? ChainJoint::Type::continuous
                                                          : ChainJoint::Type::prismatic;
    result.origin = pending;
    pending = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (axis.norm() < 1e-9) throw RobotModelError(where + "joint '" + joint.name + "' has a zero axis");
    result.axis = axis.normalized();
    if (result.type == ChainJoint::Type::continuous) {
      if (joint.limits && joint.limits->velocity > 0) result.max_velocity = joint.limits->velocity;
      result.lower = -std::numeric_limits<double>::infinity();
      result.upper = std::numeric_limits<double>::infinity();
    } else {
      // urdfdom leaves `limits` null when the file has no <limit>: reject rather than dereference.
      if (!joint.limits)
        throw RobotModelError(where + "joint '" + joint.name + "' has no <limit>; its range is unknown");
      result.lower = joint.limits->lower;
      result.upper = joint.limits->upper;
      if (joint.limits->velocity > 0) result.max_velocity = joint.limits->velocity;
      if (!(result.lower <= result.upper))
        throw RobotModelError(where + "joint '" + joint.name + "' has lower limit above its upper limit");
    }
    chain.joints.push_back(std::move(result));
  }
  chain.tip_offset = pending;
  if (chain.joints.empty())
    throw RobotModelError(where + "the chain from '" + base_link + "' to '" + tip_link + "' has no moving joint");
  return chain;
}

Eigen::Isometry3d RobotModel::pose_at_zero(const std::string& base_link, const std::string& link) const {
  if (base_link == link) return Eigen::Isometry3d::Identity();
  const urdf::ModelInterface& model = *impl_->model;
  const std::string where = impl_->source + ": ";
  for (const std::string* name : {&base_link, &link})
    if (!model.getLink(*name)) throw RobotModelError(where + "no link named '" + *name + "'");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (urdf::LinkConstSharedPtr current = model.getLink(link); current->name != base_link;) {
    const urdf::JointConstSharedPtr joint = current->parent_joint;
    if (!joint) throw RobotModelError(where + "'" + base_link + "' is not an ancestor of '" + link + "'");
    pose = to_isometry(joint->parent_to_joint_origin_transform) * pose;
    current = model.getLink(joint->parent_link_name);
  }
  return pose;
}

}  // namespace artiplan::robot
