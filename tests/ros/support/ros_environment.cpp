#include "ros_environment.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <ros/ros.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

extern char** environ;

namespace artiplan::ros::testing {

namespace {
std::string uri;

std::string scratch_directory() {
  static const std::string dir = [] {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("artiplan-ros-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path.string();
  }();
  return dir;
}
}  // namespace

int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof address;
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0)
    throw std::runtime_error("free_port: no socket");
  const int port = ntohs(address.sin_port);
  ::close(fd);
  return port;
}

const std::string& master_uri() {
  return uri;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_environment) {
  static std::atomic<int> counter{0};
  log_path_ = scratch_directory() + "/child-" + std::to_string(counter++) + ".log";
  std::vector<std::string> environment;
  for (char** e = environ; *e != nullptr; ++e) environment.emplace_back(*e);
  for (const std::string& extra : extra_environment) {
    const std::string key = extra.substr(0, extra.find('=') + 1);
    environment.erase(std::remove_if(environment.begin(), environment.end(),
                                     [&](const std::string& e) { return e.rfind(key, 0) == 0; }),
                      environment.end());
    environment.push_back(extra);
  }
  std::vector<char*> args, envp;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (const std::string& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  // fork + exec rather than posix_spawn: the child dies with this process (PR_SET_PDEATHSIG), so a crashed test
  // leaves no master or node behind. Only async-signal-safe calls between fork and exec.
  const int log = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot write " + log_path_);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ::execvpe(args[0], args.data(), envp.data());
    ::_exit(127);
  }
  ::close(log);
  if (pid_ < 0) throw std::runtime_error("cannot start " + argv[0]);
}

ChildProcess::~ChildProcess() {
  stop(2);
}

std::optional<int> ChildProcess::wait(double seconds) {
  if (status_) return status_;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  do {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
      return status_;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  } while (std::chrono::steady_clock::now() < deadline);
  return std::nullopt;
}

void ChildProcess::stop(double grace_s) {
  if (pid_ <= 0 || status_) return;
  ::kill(pid_, SIGINT);
  if (!wait(grace_s)) {
    ::kill(pid_, SIGKILL);
    wait(5);
  }
}

std::string ChildProcess::output() const {
  std::ifstream in(log_path_);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

namespace {

// One master for the test binary's process, on a port of its own (tests run in parallel under CTest), started by
// the first test that needs it and stopped after the last test.
class MasterEnvironment : public ::testing::Environment {
 public:
  static MasterEnvironment& instance() {
    static MasterEnvironment* environment = new MasterEnvironment;  // owned by gtest once registered
    return *environment;
  }
  void start() {
    if (master_) return;
    const int port = free_port();
    uri = "http://127.0.0.1:" + std::to_string(port);
    ::setenv("ROS_MASTER_URI", uri.c_str(), 1);
    ::setenv("ROS_HOSTNAME", "127.0.0.1", 1);
    ::setenv("ROS_LOG_DIR", scratch_directory().c_str(), 1);
    ::setenv("ROS_HOME", scratch_directory().c_str(), 1);
    master_ =
        std::make_unique<ChildProcess>(std::vector<std::string>{"rosmaster", "--core", "-p", std::to_string(port)});
    int argc = 1;
    char name[] = "artiplan_ros_tests";
    char* argv[] = {name, nullptr};
    ::ros::init(argc, argv, "artiplan_ros_tests",
                ::ros::init_options::AnonymousName | ::ros::init_options::NoSigintHandler);
    if (!eventually([] { return ::ros::master::check(); }, 15))
      throw std::runtime_error("rosmaster did not come up at " + uri + ":\n" + master_->output());
    ::ros::start();
    spinner_ = std::make_unique<::ros::AsyncSpinner>(4);
    spinner_->start();
  }
  void TearDown() override {
    if (master_) {
      spinner_.reset();
      ::ros::shutdown();
      master_.reset();
    }
    std::error_code ignored;
    std::filesystem::remove_all(scratch_directory(), ignored);
  }

 private:
  std::unique_ptr<ChildProcess> master_;
  std::unique_ptr<::ros::AsyncSpinner> spinner_;
};

}  // namespace

void start_master() {
  MasterEnvironment::instance().start();
}

}  // namespace artiplan::ros::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(&artiplan::ros::testing::MasterEnvironment::instance());
  return RUN_ALL_TESTS();
}
