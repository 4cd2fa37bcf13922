#pragma once
// Why the ROS side of a run cannot go on. Every wait of the node has a deadline; when it passes, one of these
// names what was waited for (the topic, the action server, the master).

#include <stdexcept>
#include <string>

#include "artiplan/outcome.hpp"

namespace artiplan::ros {

class RosError : public std::runtime_error {
 public:
  enum class Kind {
    master_unreachable,  ///< no ROS master answers at the master URI
    topic_silent,        ///< no message on a topic within the timeout
    server_missing,      ///< an action server did not appear within the timeout
    robot_not_enabled,   ///< /robot/state says the robot is not enabled (or is stopped, or in error)
    execution_failed,    ///< an action server rejected, aborted or did not finish a goal in time
    cancelled,           ///< the node's client cancelled the goal
  };
  RosError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  [[nodiscard]] Kind kind() const { return kind_; }
  /// The outcome code (artiplan/outcome.hpp): every ROS failure aborts the execution.
  [[nodiscard]] Code code() const { return Code::aborted; }

 private:
  Kind kind_;
};

}  // namespace artiplan::ros
