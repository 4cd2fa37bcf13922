#pragma once
// An independent witness for emitted trajectories: it shares no code with the planning-side collision check.
// - Kinematics: Baxter's Denavit–Hartenberg table (standard DH, which reproduces the URDF), not the URDF chain.
// - Geometry: capsules along the DH skeleton and the fingers, smaller than the planning model's shapes (so a
//   contact here is a real contact there), with its own segment–segment distance.
// - Motion: the trajectory JSON sampled densely in time with cubic Hermite interpolation, as a controller would;
//   the object is moved by the grippers (a closed gripper drags the link it holds), not by the planner's schedule.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace artiplan::robot::independent {

constexpr double pi = std::numbers::pi;

/// Standard DH: RotZ(θ+offset)·TransZ(d)·TransX(a)·RotX(α); rows s0..w2, ending at *_hand.
inline Eigen::Isometry3d dh(double theta, double d, double a, double alpha) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(0, 0, d));
  t.translate(Eigen::Vector3d(a, 0, 0));
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return t;
}

/// The DH frames of one arm (side +1 left, −1 right): [0] the s0 base, then after each of the 7 rows.
inline std::array<Eigen::Isometry3d, 8> dh_frames(int side, const Eigen::VectorXd& q) {
  static const double offset[7] = {0, pi / 2, 0, 0, 0, 0, 0};
  static const double d[7] = {0.27035, 0, 0.36442, 0, 0.37429, 0, 0.229525};
  static const double a[7] = {0.069, 0, 0.069, 0, 0.010, 0, 0};
  static const double alpha[7] = {-pi / 2, pi / 2, -pi / 2, pi / 2, -pi / 2, pi / 2, 0};
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translate(Eigen::Vector3d(0.024645, side * 0.219645, 0.118588));
  base.rotate(Eigen::AngleAxisd(side * 0.7854, Eigen::Vector3d::UnitZ()));
  base.translate(Eigen::Vector3d(0.055695, 0, 0.011038));
  std::array<Eigen::Isometry3d, 8> frames;
  frames[0] = base;
  for (int i = 0; i < 7; ++i) frames[i + 1] = frames[i] * dh(q[i] + offset[i], d[i], a[i], alpha[i]);
  return frames;
}

struct Capsule {
  Eigen::Vector3d a, b;
  double radius;
  std::string name;
};

/// Closest distance between segments p1q1 and p2q2 (clamped closest-point parameters).
inline double segment_distance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                               const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r);
  double s = 0, t = 0;
  if (a < 1e-12 && e < 1e-12) return r.norm();
  if (a < 1e-12) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e < 1e-12) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-12 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).norm();
}

/// An arm as capsules: upper arm, forearm, wrist+hand along the DH skeleton, the palm and the two fingers.
/// `opening` is each finger's travel out from closed (0 … 0.020833 m).
inline std::vector<Capsule> arm_capsules(int side, const Eigen::VectorXd& q, double opening) {
  const auto f = dh_frames(side, q);
  const Eigen::Isometry3d hand = f[7];
  const auto in_hand = [&](double x, double y, double z) { return Eigen::Vector3d(hand * Eigen::Vector3d(x, y, z)); };
  const double tip = 0.1577;  // the gripper endpoint, hand + z
  const double finger_y = 0.0125 + opening;
  return {
      {f[2].translation(), f[3].translation(), 0.04, "upper arm"},
      {f[4].translation(), f[5].translation(), 0.04, "forearm"},
      {f[6].translation(), hand.translation(), 0.035, "wrist"},
      {hand.translation(), in_hand(0, 0, tip - 0.04), 0.02, "palm"},
      {in_hand(0, finger_y, 0.025 + 0.03), in_hand(0, finger_y, tip - 0.001), 0.004, "finger"},
      {in_hand(0, -finger_y, 0.025 + 0.03), in_hand(0, -finger_y, tip - 0.001), 0.004, "finger"},
  };
}

inline Eigen::Vector3d tip_position(int side, const Eigen::VectorXd& q) {
  return dh_frames(side, q)[7] * Eigen::Vector3d(0, 0, 0.1577);
}

/// The trajectory JSON at time t (cubic Hermite between knots).
struct Sampler {
  const nlohmann::json& document;
  std::vector<double> times;
  explicit Sampler(const nlohmann::json& doc) : document(doc) {
    for (const auto& point : doc["arms"][0]["points"]) times.push_back(point["t"].get<double>());
  }
  [[nodiscard]] Eigen::VectorXd at(std::size_t arm, double t, int derivative = 0) const {
    const auto& points = document["arms"][arm]["points"];
    std::size_t k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
    k = std::clamp<std::size_t>(k, 1, times.size() - 1) - 1;
    while (k + 1 < times.size() - 1 && times[k + 1] - times[k] <= 0) ++k;
    const double h = times[k + 1] - times[k];
    const std::size_t n = points[k]["positions"].size();
    Eigen::VectorXd out(static_cast<Eigen::Index>(n));
    const double s = h > 0 ? std::clamp((t - times[k]) / h, 0.0, 1.0) : 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double p0 = points[k]["positions"][j], p1 = points[k + 1]["positions"][j];
      const double v0 = points[k]["velocities"][j], v1 = points[k + 1]["velocities"][j];
      double value = 0;
      if (h <= 0) {
        value = derivative == 0 ? p1 : 0;
      } else if (derivative == 0) {
        value = (2 * s * s * s - 3 * s * s + 1) * p0 + (s * s * s - 2 * s * s + s) * h * v0 +
                (-2 * s * s * s + 3 * s * s) * p1 + (s * s * s - s * s) * h * v1;
      } else if (derivative == 1) {
        value = ((6 * s * s - 6 * s) * p0 + (3 * s * s - 4 * s + 1) * h * v0 + (-6 * s * s + 6 * s) * p1 +
                 (3 * s * s - 2 * s) * h * v1) /
                h;
      } else {
        value = ((12 * s - 6) * p0 + (6 * s - 4) * h * v0 + (-12 * s + 6) * p1 + (6 * s - 2) * h * v1) / (h * h);
      }
      out[static_cast<Eigen::Index>(j)] = value;
    }
    return out;
  }
};

/// The scene the witness needs: the table top plane, the object on it, the links' width and height.
struct World {
  double table_x = 0.65, table_y = 0, table_z = -0.155, table_yaw_deg = 0;
  double base_x = 0, base_y = 0, base_theta_deg = 0;
  std::vector<double> lengths;
  std::vector<double> absolute_deg;  ///< initial
  double link_height = 0.02;
  double link_radius = 0.009;  ///< a capsule inside the link's box
};

struct Verdict {
  std::size_t samples = 0;
  std::optional<std::string> collision;  ///< the first contact found, with its time
};

/// Dense sampling (every `dt` seconds) of the trajectory: arm–arm, arm–table, arm–torso, arm–object.
inline Verdict check_trajectory(const nlohmann::json& document, World world, double dt = 0.002) {
  const Sampler sampler(document);
  const double duration = sampler.times.back();
  const int sides[2] = {document["arms"][0]["name"] == "left" ? 1 : -1, document["arms"][1]["name"] == "left" ? 1 : -1};
  // Gripper state over time: closed from the event on (the fingers start to close), open from the event on.
  const auto closed_at = [&](std::size_t arm, double t) {
    bool closed = false;
    for (const auto& event : document["arms"][arm]["gripper"])
      if (event["t"].get<double>() <= t) closed = event["state"] == "closed";
    return closed;
  };
  const double yaw = world.table_yaw_deg * pi / 180;
  const auto to_table = [&](const Eigen::Vector3d& p) {  // base frame → table frame (x, y)
    const double dx = p.x() - world.table_x, dy = p.y() - world.table_y;
    return Eigen::Vector2d(std::cos(yaw) * dx + std::sin(yaw) * dy, -std::sin(yaw) * dx + std::cos(yaw) * dy);
  };
  const auto points_of = [&](const std::vector<double>& absolute) {
    std::vector<Eigen::Vector2d> p{{world.base_x, world.base_y}};
    for (std::size_t k = 0; k < absolute.size(); ++k) {
      const double h = (world.base_theta_deg + absolute[k]) * pi / 180;
      p.push_back(p.back() + world.lengths[k] * Eigen::Vector2d(std::cos(h), std::sin(h)));
    }
    return p;
  };
  const auto nearest_link = [&](const std::vector<double>& absolute, const Eigen::Vector2d& at) {
    const auto p = points_of(absolute);
    std::size_t best = 0;
    double best_distance = 1e9;
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      const double d = segment_distance({p[k].x(), p[k].y(), 0}, {p[k + 1].x(), p[k + 1].y(), 0}, {at.x(), at.y(), 0},
                                        {at.x(), at.y(), 0});
      if (d < best_distance) best_distance = d, best = k + 1;
    }
    return best_distance < 0.01 ? best : 0;  // 1-based, 0: not on a link
  };
  Verdict verdict;
  std::vector<double> absolute = world.absolute_deg;
  std::size_t grasped[2] = {0, 0};
  bool was_closed[2] = {false, false};
  for (double t = 0; t <= duration + 1e-9; t += dt) {
    ++verdict.samples;
    Eigen::VectorXd q[2] = {sampler.at(0, t), sampler.at(1, t)};
    std::vector<Capsule> arms[2];
    for (std::size_t a = 0; a < 2; ++a) {
      const bool closed = closed_at(a, t);
      const Eigen::Vector3d tip = tip_position(sides[a], q[a]);
      if (closed && !was_closed[a]) grasped[a] = nearest_link(absolute, to_table(tip));
      if (!closed) grasped[a] = 0;
      was_closed[a] = closed;
      arms[a] = arm_capsules(sides[a], q[a], closed ? 0.0 : 0.020833);
    }
    // The closed gripper on the higher link drags it (and the links after it) round its joint.
    const std::size_t mover = grasped[0] > grasped[1] ? 0 : 1;
    if (const std::size_t link = grasped[mover]; link > 0) {
      const auto p = points_of(absolute);
      const Eigen::Vector2d tip = to_table(tip_position(sides[mover], q[mover]));
      const Eigen::Vector2d from_joint = tip - p[link - 1];
      if (from_joint.norm() > 0.02) {
        const double heading = std::atan2(from_joint.y(), from_joint.x()) * 180 / pi - world.base_theta_deg;
        double delta = std::remainder(heading - absolute[link - 1], 360.0);
        for (std::size_t k = link - 1; k < absolute.size(); ++k) absolute[k] += delta;
      }
    }
    const auto fail = [&](const std::string& what) {
      verdict.collision = what + " at t = " + std::to_string(t) + " s";
      return verdict;
    };
    // Arm–arm.
    for (const Capsule& c0 : arms[0])
      for (const Capsule& c1 : arms[1])
        if (segment_distance(c0.a, c0.b, c1.a, c1.b) < c0.radius + c1.radius)
          return fail("arm 0 " + c0.name + " touches arm 1 " + c1.name);
    // Arm–table (the top plane), arm–torso (a box inside the torso), arm–object.
    const auto links = points_of(absolute);
    for (std::size_t a = 0; a < 2; ++a)
      for (std::size_t c = 0; c < arms[a].size(); ++c) {
        const Capsule& capsule = arms[a][c];
        if (std::min(capsule.a.z(), capsule.b.z()) - capsule.radius < world.table_z)
          return fail("arm " + std::to_string(a) + " " + capsule.name + " below the table top");
        for (int k = 0; k <= 20; ++k) {
          const Eigen::Vector3d p = capsule.a + (capsule.b - capsule.a) * (k / 20.0);
          const Eigen::Vector3d nearest(std::clamp(p.x(), -0.2, 0.18), std::clamp(p.y(), -0.15, 0.15),
                                        std::clamp(p.z(), -0.05, 0.85));
          if (c >= 1 && (p - nearest).norm() < capsule.radius)
            return fail("arm " + std::to_string(a) + " " + capsule.name + " touches the torso");
        }
        const bool finger = capsule.name == "finger";
        for (std::size_t k = 0; k + 1 < links.size(); ++k) {
          if (finger && grasped[a] == k + 1) continue;  // the fingers hold this link
          const auto lift = [&](const Eigen::Vector2d& p2) {
            const Eigen::Vector3d local(p2.x(), p2.y(), world.link_height / 2);
            return Eigen::Vector3d(world.table_x + std::cos(yaw) * local.x() - std::sin(yaw) * local.y(),
                                   world.table_y + std::sin(yaw) * local.x() + std::cos(yaw) * local.y(),
                                   world.table_z + local.z());
          };
          // Shortened by the link's radius at both ends, so that neighbours' end caps do not count.
          const Eigen::Vector2d along = (links[k + 1] - links[k]).normalized() * world.link_radius;
          if (segment_distance(capsule.a, capsule.b, lift(links[k] + along), lift(links[k + 1] - along)) <
              capsule.radius + world.link_radius)
            return fail("arm " + std::to_string(a) + " " + capsule.name + " touches l" + std::to_string(k + 1));
        }
      }
  }
  return verdict;
}

/// Limits and continuity of the emitted knots: velocities within the arm's limits, accelerations (from the
/// Hermite pieces) within the bound, and positions/velocities continuous (same knot values at equal times).
struct LimitsVerdict {
  double worst_velocity_ratio = 0;   ///< max |v| / limit over knots and dense samples
  double worst_acceleration = 0;     ///< rad/s²
  double worst_limit_violation = 0;  ///< rad beyond a position limit
  double worst_position_jump = 0;    ///< between consecutive knots at the same time
};
inline LimitsVerdict check_limits(const nlohmann::json& document, double dt = 0.002) {
  LimitsVerdict verdict;
  const Sampler sampler(document);
  for (std::size_t a = 0; a < document["arms"].size(); ++a) {
    const auto& arm = document["arms"][a];
    const auto& points = arm["points"];
    for (std::size_t k = 0; k + 1 < points.size(); ++k)
      if (points[k + 1]["t"].get<double>() - points[k]["t"].get<double>() <= 1e-12)
        for (std::size_t j = 0; j < points[k]["positions"].size(); ++j) {
          verdict.worst_position_jump = std::max(
              {verdict.worst_position_jump,
               std::abs(points[k + 1]["positions"][j].get<double>() - points[k]["positions"][j].get<double>()),
               std::abs(points[k + 1]["velocities"][j].get<double>() - points[k]["velocities"][j].get<double>())});
        }
    for (double t = 0; t <= sampler.times.back(); t += dt) {
      const Eigen::VectorXd q = sampler.at(a, t), v = sampler.at(a, t, 1), acc = sampler.at(a, t, 2);
      for (Eigen::Index j = 0; j < q.size(); ++j) {
        const auto jj = static_cast<std::size_t>(j);
        verdict.worst_velocity_ratio =
            std::max(verdict.worst_velocity_ratio, std::abs(v[j]) / arm["max_velocity"][jj].get<double>());
        verdict.worst_acceleration = std::max(verdict.worst_acceleration, std::abs(acc[j]));
        verdict.worst_limit_violation = std::max({verdict.worst_limit_violation, arm["lower"][jj].get<double>() - q[j],
                                                  q[j] - arm["upper"][jj].get<double>()});
      }
    }
  }
  return verdict;
}

}  // namespace artiplan::robot::independent
