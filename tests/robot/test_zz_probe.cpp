#include <gtest/gtest.h>
#include <iostream>
#include "artiplan/robot/collision.hpp"
#include "baxter_fixture.hpp"
using namespace artiplan::robot;
TEST(Probe, Untuck) {
  Scene scene;
  auto arms = make_arms(artiplan::robot::testing::baxter(), scene);
  auto geo = load_collision_geometry(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter_collision.json");
  artiplan::articulated::ArticulatedObject object{{0.2, 0.2, 0.2}, {0, -0.2, 90}};
  CollisionChecker checker(geo, arms, scene, object);
  WorldState w{{{arms[0].start, false, 0}, {arms[1].start, false, 0}}, {0, 0, 0}};
  auto c = checker.check(w);
  std::cout << (c ? c->describe() : "free") << "\n";
  for (int a = 0; a < 2; ++a) for (auto& p : checker.place_arm(a, arms[a].start, false))
    std::cout << arms[a].name << "." << p.shape->name << " " << p.pose.translation().transpose() << "\n";
}
