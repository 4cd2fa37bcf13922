#pragma once
// The tests' ROS world: a rosmaster of their own on a free loopback port (started by the first test that needs it,
// stopped after the last), this process initialised against it, and the node under test run as a child process.

#include <optional>
#include <string>
#include <vector>

namespace artiplan::ros::testing {

/// A TCP port on 127.0.0.1 that nothing listens on right now.
int free_port();

/// Starts the tests' master (once per process; it stops after the last test) and initialises this process on it.
void start_master();
/// The master's URI (valid once started).
const std::string& master_uri();

/// A child process with its stderr (and stdout) in a file; killed, if still running, when destroyed.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_environment = {});
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  /// The exit code if it ended within `seconds` (std::nullopt if it still runs, -signal if killed by a signal).
  std::optional<int> wait(double seconds);
  /// SIGINT, then SIGKILL if it has not ended after `grace_s`.
  void stop(double grace_s = 3);
  [[nodiscard]] std::string output() const;

 private:
  int pid_ = -1;
  std::optional<int> status_;
  std::string log_path_;
};

/// Waits (spinning the clock, up to `seconds`) until `ready()` holds.
template <typename Ready>
bool eventually(Ready ready, double seconds);

}  // namespace artiplan::ros::testing

#include <chrono>
#include <thread>

template <typename Ready>
bool artiplan::ros::testing::eventually(Ready ready, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return ready();
}
