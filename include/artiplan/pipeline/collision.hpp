#pragma once
// A geometric test the loop hands to the planner as a state pruner: configurations in which the object would lie
// on itself (two links crossing, or a link folded back onto its neighbour) cannot exist on the table, so the
// search never goes through them.

#include <functional>
#include <vector>

#include "artiplan/articulated/codec.hpp"
#include "artiplan/articulated/object.hpp"
#include "artiplan/search/search.hpp"
#include "artiplan/task/task.hpp"

namespace artiplan::pipeline {

/// Whether any two links of the chain touch, other than neighbours at their shared joint. `clearance_m` widens the
/// links (half their width): links closer than twice the clearance count as touching.
bool self_colliding(const articulated::ArticulatedObject& object, const std::vector<double>& absolute_deg,
                    double clearance_m = 0.02);

/// A pruner for tasks of the articulated models: reads each state's configuration through the codec's binding
/// (absolute orientations in degrees) and rejects it when `accept` says no. The binding must outlive the pruner.
search::StatePruner configuration_pruner(const articulated::Codec::Binding& binding,
                                         std::function<bool(const std::vector<double>& absolute_deg)> accept);

}  // namespace artiplan::pipeline
