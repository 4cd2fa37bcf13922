// The FCL collision checker: shapes placed by the arms' forward kinematics, AABB culling, then FCL's narrow phase
// for the enabled pairs.
#include "artiplan/robot/collision.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <stdexcept>

#include "artiplan/robot/urdf.hpp"

namespace artiplan::robot {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> make_geometry(const CollisionShape& shape, double padding) {
  switch (shape.kind) {
    case CollisionShape::Kind::box:
      return std::make_shared<fcl::Boxd>(shape.size.x() + 2 * padding, shape.size.y() + 2 * padding,
                                         shape.size.z() + 2 * padding);
    case CollisionShape::Kind::cylinder:
      return std::make_shared<fcl::Cylinderd>(shape.size.x() + padding, shape.size.y() + 2 * padding);
    case CollisionShape::Kind::sphere:
      return std::make_shared<fcl::Sphered>(shape.size.x() + padding);
  }
  throw std::logic_error("unknown shape kind");
}

/// One placed FCL object with its label.
struct Object {
  std::string label;
  std::unique_ptr<fcl::CollisionObjectd> fcl;
  void place(const Eigen::Isometry3d& pose) {
    fcl->setTransform(fcl::Transform3d(pose.matrix()));
    fcl->computeAABB();
  }
};

Object make_object(std::string label, const std::shared_ptr<fcl::CollisionGeometryd>& geometry,
                   const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity()) {
  Object object{std::move(label), std::make_unique<fcl::CollisionObjectd>(geometry)};
  object.place(pose);
  return object;
}

/// An arm's shape bound to the chain: which frame it rides on.
struct ArmShape {
  CollisionShape shape;
  std::size_t frame = 0;  ///< index into link_frames(): joint frame, or dof for the tip
  Eigen::Isometry3d extra = Eigen::Isometry3d::Identity();  ///< tip frame offset (tip_frames), else identity
  Object object;
};

struct ArmModel {
  Arm arm;
  std::vector<ArmShape> shapes;
  std::vector<double> lever;  ///< per joint: bound on the distance from the joint's axis to any point moved by it
};

}  // namespace

struct CollisionChecker::Impl {
  CollisionOptions options;
  double finger_travel = 0;
  std::vector<ArmModel> arms;
  std::vector<Object> fixed;   ///< body shapes (only `body` arm shapes are checked against them) ...
  std::size_t body_count = 0;  ///< ... the first body_count of `fixed`; the rest is the table
  std::vector<Object> links;
  std::vector<double> link_lengths;
  double link_width = 0, link_height = 0;
  articulated::ArticulatedObject object;
  TableFrame table;
  std::set<std::pair<std::string, std::string>> disabled;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> self_pairs;  ///< per arm: shape indices checked
  mutable std::uint64_t checks = 0;
  fcl::CollisionRequestd request;

  Impl(const CollisionGeometry& geometry, const std::vector<Arm>& arm_list, const Scene& scene,
       const articulated::ArticulatedObject& object_in, CollisionOptions options_in)
      : options(options_in), finger_travel(geometry.finger_travel), object(object_in), table(scene.table) {
    if (arm_list.size() != 2) throw std::invalid_argument("the collision model needs two arms");
    if (scene.object_base) object.base = *scene.object_base;
    request.gjk_solver_type = fcl::GJKSolverType::GST_INDEP;  // FCL issue #508: libccd box–box is unreliable
    for (const Arm& arm : arm_list) arms.push_back(build_arm(geometry, arm));
    for (const auto& pair : geometry.arm_arm_disabled) disabled.insert(pair);
    for (const ArmModel& model : arms) {
      std::vector<std::pair<std::size_t, std::size_t>> pairs;
      const auto index = [&](const std::string& name) -> std::optional<std::size_t> {
        for (std::size_t k = 0; k < model.shapes.size(); ++k)
          if (model.shapes[k].shape.name == name) return k;
        return std::nullopt;
      };
      for (const auto& [first, second] : geometry.self_enabled) {
        const std::optional<std::size_t> a = index(first), b = index(second);
        if (!a || !b)
          throw RobotModelError("collision geometry: self_enabled: arm '" + model.arm.name + "' has no shape '" +
                                (a ? second : first) + "'");
        pairs.emplace_back(*a, *b);
      }
      self_pairs.push_back(std::move(pairs));
    }
    for (const CollisionShape& shape : geometry.body) {
      fixed.push_back(make_object("body." + shape.name, make_geometry(shape, 0), shape.offset));
    }
    body_count = fixed.size();
    // The table: a slab under the top surface, turned with the table frame.
    const double yaw = scene.table.yaw_deg * std::numbers::pi / 180;
    Eigen::Isometry3d table_pose = Eigen::Isometry3d::Identity();
    table_pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    table_pose.translation() = Eigen::Vector3d(scene.table.x, scene.table.y, scene.table.z);
    table_pose =
        table_pose * Eigen::Translation3d((scene.table.min_x + scene.table.max_x) / 2,
                                          (scene.table.min_y + scene.table.max_y) / 2, -scene.table.thickness / 2);
    fixed.push_back(
        make_object("table",
                    std::make_shared<fcl::Boxd>(scene.table.max_x - scene.table.min_x,
                                                scene.table.max_y - scene.table.min_y, scene.table.thickness),
                    table_pose));
    link_lengths = object.link_lengths;
    link_width = scene.links.width;
    link_height = scene.links.height;
    for (std::size_t k = 0; k < link_lengths.size(); ++k)
      links.push_back(make_object("l" + std::to_string(k + 1),
                                  std::make_shared<fcl::Boxd>(link_lengths[k], link_width, link_height)));
  }

  ArmModel build_arm(const CollisionGeometry& geometry, const Arm& arm) const {
    ArmModel model{arm, {}, {}};
    const KinematicChain& chain = arm.chain;
    const std::size_t dof = chain.dof();
    std::vector<CollisionShape> shapes = geometry.arm;
    if (const auto tips = geometry.fingertips.find(arm.name); tips != geometry.fingertips.end())
      shapes.insert(shapes.end(), tips->second.begin(), tips->second.end());
    for (const CollisionShape& shape : shapes) {
      ArmShape placed{shape, dof, Eigen::Isometry3d::Identity(), {}};
      if (shape.frame == "tip") {
        placed.frame = dof;
      } else if (const auto tip_frame = geometry.tip_frames.find(shape.frame); tip_frame != geometry.tip_frames.end()) {
        placed.frame = dof;
        placed.extra = tip_frame->second;
      } else {
        bool found = false;
        for (std::size_t j = 0; j < dof && !found; ++j) {
          const std::string& name = chain.joints[j].name;
          if (name == shape.frame ||
              (name.size() > shape.frame.size() &&
               name.compare(name.size() - shape.frame.size(), shape.frame.size(), shape.frame) == 0 &&
               name[name.size() - shape.frame.size() - 1] == '_')) {
            placed.frame = j;
            found = true;
          }
        }
        if (!found)
          throw RobotModelError("collision geometry: arm '" + arm.name + "': shape '" + shape.name + "': frame '" +
                                shape.frame + "' is neither a joint of the chain, nor 'tip', nor a tip frame");
      }
      placed.object = make_object(arm.name + "." + shape.name, make_geometry(shape, options.padding));
      model.shapes.push_back(std::move(placed));
    }
    // Lever arms: the distance from joint j's origin to a point of a shape on frame f is at most the chain's
    // offsets from j to f plus the shape's own reach in f (triangle inequality).
    model.lever.assign(dof, 0.0);
    for (const ArmShape& placed : model.shapes) {
      const double reach = placed.extra.translation().norm() + placed.shape.offset.translation().norm() +
                           placed.shape.bounding_radius() + finger_travel + options.padding;
      for (std::size_t j = 0; j < dof && j <= placed.frame; ++j) {
        double along = 0;
        for (std::size_t k = j + 1; k <= placed.frame && k < dof; ++k)
          along += chain.joints[k].origin.translation().norm();
        if (placed.frame == dof) along += chain.tip_offset.translation().norm();
        model.lever[j] = std::max(model.lever[j], along + reach);
      }
    }
    return model;
  }

  void place_arm(ArmModel& model, const Eigen::VectorXd& q, bool closed) const {
    const std::vector<Eigen::Isometry3d> frames = link_frames(model.arm.chain, q);
    for (ArmShape& placed : model.shapes) {
      Eigen::Isometry3d pose = frames[placed.frame] * placed.extra;
      if (placed.shape.finger != 0 && !closed)
        pose = pose * Eigen::Translation3d(0, placed.shape.finger * finger_travel, 0);
      placed.object.place(pose * placed.shape.offset);
    }
  }

  void place_links(const std::vector<double>& absolute_deg) {
    const std::vector<articulated::Point2> points = articulated::chain_points(object, absolute_deg);
    const double yaw = table.yaw_deg * std::numbers::pi / 180;
    const Eigen::Isometry3d table_pose =
        Eigen::Translation3d(table.x, table.y, table.z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
    for (std::size_t k = 0; k < links.size(); ++k) {
      const double heading = (object.base.theta_deg + absolute_deg[k]) * std::numbers::pi / 180;
      const Eigen::Isometry3d pose = table_pose *
                                     Eigen::Translation3d((points[k].x + points[k + 1].x) / 2,
                                                          (points[k].y + points[k + 1].y) / 2, link_height / 2) *
                                     Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ());
      links[k].place(pose);
    }
  }

  bool collide(const Object& a, const Object& b) const {
    if (!a.fcl->getAABB().overlap(b.fcl->getAABB())) return false;
    fcl::CollisionResultd result;
    fcl::collide(a.fcl.get(), b.fcl.get(), request, result);
    return result.isCollision();
  }

  std::optional<Contact> check_placed(const WorldState& state) const {
    ++checks;
    for (std::size_t a = 0; a < arms.size(); ++a) {
      const ArmState& arm_state = state.arms[a];
      for (const ArmShape& placed : arms[a].shapes) {
        for (std::size_t f = 0; f < fixed.size(); ++f) {
          if (f < body_count && !placed.shape.body) continue;
          if (collide(placed.object, fixed[f])) return Contact{placed.object.label, fixed[f].label};
        }
        for (std::size_t k = 0; k < links.size(); ++k) {
          // The fingers closed on a link touch it by design: only that pair is exempt.
          if (placed.shape.finger != 0 && arm_state.closed && arm_state.grasped_link == k + 1) continue;
          if (collide(placed.object, links[k])) return Contact{placed.object.label, links[k].label};
        }
      }
    }
    for (std::size_t a = 0; a < arms.size(); ++a)
      for (const auto& [first, second] : self_pairs[a])
        if (collide(arms[a].shapes[first].object, arms[a].shapes[second].object))
          return Contact{arms[a].shapes[first].object.label, arms[a].shapes[second].object.label};
    for (const ArmShape& first : arms[0].shapes)
      for (const ArmShape& second : arms[1].shapes) {
        if (disabled.count({first.shape.name, second.shape.name}) != 0) continue;
        if (collide(first.object, second.object)) return Contact{first.object.label, second.object.label};
      }
    return std::nullopt;
  }

  std::optional<Contact> check(const WorldState& state) {
    validate(state);
    for (std::size_t a = 0; a < arms.size(); ++a) place_arm(arms[a], state.arms[a].q, state.arms[a].closed);
    place_links(state.absolute_deg);
    return check_placed(state);
  }

  void validate(const WorldState& state) const {
    if (state.arms.size() != arms.size()) throw std::invalid_argument("collision check: expected two arm states");
    for (std::size_t a = 0; a < arms.size(); ++a)
      if (static_cast<std::size_t>(state.arms[a].q.size()) != arms[a].arm.chain.dof())
        throw std::invalid_argument("collision check: arm '" + arms[a].arm.name + "' needs " +
                                    std::to_string(arms[a].arm.chain.dof()) + " joint values");
    if (state.absolute_deg.size() != links.size())
      throw std::invalid_argument("collision check: expected " + std::to_string(links.size()) + " link orientations");
  }

  [[nodiscard]] std::size_t samples_for(const WorldState& from, const WorldState& to) const {
    validate(from);
    validate(to);
    double motion = 0;
    for (std::size_t a = 0; a < arms.size(); ++a) {
      double arm_motion = 0;
      for (std::size_t j = 0; j < arms[a].lever.size(); ++j)
        arm_motion +=
            std::abs(to.arms[a].q[static_cast<Eigen::Index>(j)] - from.arms[a].q[static_cast<Eigen::Index>(j)]) *
            arms[a].lever[j];
      motion = std::max(motion, arm_motion);
    }
    double object_motion = 0;
    for (std::size_t k = 0; k < links.size(); ++k) {
      const double turn = std::abs(to.absolute_deg[k] - from.absolute_deg[k]) * std::numbers::pi / 180;
      object_motion += link_lengths[k] * turn;
      motion = std::max(motion, object_motion + std::hypot(link_width, link_height) / 2 * turn);
    }
    return std::max<std::size_t>(2, static_cast<std::size_t>(std::ceil(motion / options.max_sample_motion)) + 1);
  }
};

CollisionChecker::CollisionChecker(const CollisionGeometry& geometry, const std::vector<Arm>& arms, const Scene& scene,
                                   const articulated::ArticulatedObject& object, CollisionOptions options)
    : impl_(std::make_unique<Impl>(geometry, arms, scene, object, options)) {}
CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

std::optional<Contact> CollisionChecker::check(const WorldState& state) const {
  return impl_->check(state);
}

std::size_t CollisionChecker::samples_for(const WorldState& from, const WorldState& to) const {
  return impl_->samples_for(from, to);
}

std::optional<Contact> CollisionChecker::check_motion(const WorldState& from, const WorldState& to,
                                                      double* fraction) const {
  const std::size_t samples = impl_->samples_for(from, to);
  WorldState state = from;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(samples - 1);
    for (std::size_t a = 0; a < state.arms.size(); ++a) state.arms[a].q = (1 - t) * from.arms[a].q + t * to.arms[a].q;
    for (std::size_t k = 0; k < state.absolute_deg.size(); ++k)
      state.absolute_deg[k] = (1 - t) * from.absolute_deg[k] + t * to.absolute_deg[k];
    if (std::optional<Contact> contact = impl_->check(state)) {
      if (fraction != nullptr) *fraction = t;
      return contact;
    }
  }
  return std::nullopt;
}

std::vector<PlacedShape> CollisionChecker::place_arm(std::size_t arm, const Eigen::VectorXd& q, bool closed) const {
  const ArmModel& model = impl_->arms.at(arm);
  const std::vector<Eigen::Isometry3d> frames = link_frames(model.arm.chain, q);
  std::vector<PlacedShape> placed;
  for (const ArmShape& shape : model.shapes) {
    Eigen::Isometry3d pose = frames[shape.frame] * shape.extra;
    if (shape.shape.finger != 0 && !closed)
      pose = pose * Eigen::Translation3d(0, shape.shape.finger * impl_->finger_travel, 0);
    placed.push_back({&shape.shape, pose * shape.shape.offset});
  }
  return placed;
}

std::size_t CollisionChecker::num_arms() const {
  return impl_->arms.size();
}
const Arm& CollisionChecker::arm(std::size_t index) const {
  return impl_->arms.at(index).arm;
}
std::uint64_t CollisionChecker::checks() const {
  return impl_->checks;
}

}  // namespace artiplan::robot
