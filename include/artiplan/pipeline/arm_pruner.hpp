#pragma once
// The planner asks the arms: a state pruner under which every plan found can be executed by the robot, rotation by
// rotation. A configuration is kept only when the rotations between it and every configuration kept before that
// is one step away (its parent in the search is one of them) can be executed both ways (robot::RotationTest: an
// arm assignment reaches every waypoint, free of collisions along the sweep of the arc). Any two neighbours on a
// path the search returns were both kept, and the later of them checked the rotation between them, whichever
// engine searched and whichever way it went. It is conservative: a configuration refused because one of its
// neighbours cannot reach it is refused for every way in.

#include <functional>
#include <memory>
#include <vector>

#include "artiplan/articulated/codec.hpp"
#include "artiplan/robot/rotation_test.hpp"
#include "artiplan/search/search.hpp"

namespace artiplan::pipeline {

/// The pruner for one search from `initial_steps` (absolute orientations in steps of `granularity_deg`; always
/// kept). `accept` is asked first (e.g. the self-collision and workspace test; may be empty). The binding and
/// the test must outlive the pruner; the test's caches are kept across searches. Safe to call from the threads of
/// a portfolio.
search::StatePruner arm_pruner(const articulated::Codec::Binding& binding, std::shared_ptr<robot::RotationTest> test,
                               int granularity_deg, const std::vector<int>& initial_steps,
                               std::function<bool(const std::vector<double>& absolute_deg)> accept);

}  // namespace artiplan::pipeline
