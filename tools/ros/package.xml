<?xml version="1.0"?>
<!-- Lets roslaunch find artiplan_node (installed to lib/artiplan_ros/) and the launch file (share/artiplan_ros/). -->
<package format="2">
  <name>artiplan_ros</name>
  <version>0.1.0</version>
  <description>artiplan as a ROS 1 node between Baxter's head camera and its arms.</description>
  <maintainer email="artiplan@example.org">artiplan</maintainer>
  <license>MIT</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
</package>
