// artiplan_node: see include/artiplan/ros/node.hpp and docs/ros.md.
#include "artiplan/ros/node.hpp"

int main(int argc, char** argv) {
  return artiplan::ros::run_node(argc, argv);
}
