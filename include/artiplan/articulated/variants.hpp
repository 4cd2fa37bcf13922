#pragma once
// Further faithful PDDL encodings of the conditional model (absolute orientations), next to the bundled two of
// encoding.hpp: the planner must not depend on how an encoding names or lists things.
//
// - `authors`: the seed authors' own encoding (mixed-case names, HasAngle, a Fixed ground link, Affected facts
//   for both links of every joint, L·(L−1) of them).
// - `two_sided`: rotations of either side of a joint, each exact: the side ?link is on turns, the other is held.
//
// The kinematic reading of each variant's actions is `variant_rotation`; the faithfulness tests compare it with
// the PDDL successors.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/encoding.hpp"

namespace artiplan::articulated {

enum class Variant { authors, two_sided };
const char* to_string(Variant variant);
/// "authors" or "two-sided"; nullopt for any other name.
std::optional<Variant> variant_named(std::string_view name);

/// Path of the variant's domain file, relative to the domains/ directory.
std::string domain_path(Variant variant);

/// The problem text for the variant's domain (ProblemSpec as for encode_problem: absolute orientations).
std::string encode_problem(Variant variant, const ProblemSpec& spec);

/// Which side of a joint turns.
enum class Side { downstream, upstream };

/// A rotation of one side of joint j_`joint` by direction·angle_deg while the other side is held: downstream
/// turns l_joint..ln (as Rotation does), upstream turns l1..l_{joint-1} (the object lies free on the table;
/// orientations are in the frame of the hidden link l0, which never turns). `joint` = n+1 names the free end of
/// ln: its upstream side is the whole object.
struct SidedRotation {
  std::size_t joint = 1;
  Side side = Side::downstream;
  int direction = +1;
  double angle_deg = 0;
};

/// The absolute orientations after a sided rotation.
std::vector<double> apply_rotation(const std::vector<double>& absolute, const SidedRotation& rotation);

/// The physical rotation a ground action of the variant performs (names as generated, any case). Throws
/// std::invalid_argument when the call is not one of the variant's actions on this object.
///
/// In the authors' encoding, rotating the downstream link l_d about j_d is the downstream rotation of j_d.
/// Rotating the upstream link l_{d-1} about j_d steps j_d together with j_1..j_{d-1}, i.e. turns l1..l_d: the
/// upstream rotation of j_{d+1} (for d = n, of the free end: the whole object turns).
SidedRotation variant_rotation(Variant variant, const ProblemSpec& spec, const plan::PlanStep& call);

/// The absolute orientations (degrees) a planner state of the variant describes, from its atoms as printed
/// (case-insensitive; other atoms ignored). Throws std::invalid_argument when a joint has no angle, or two.
std::vector<double> decode_variant_state(Variant variant, const ProblemSpec& spec,
                                         const std::vector<std::string>& atoms);

}  // namespace artiplan::articulated
