<!-- artiplan_node between Baxter's head camera and its arms (docs/ros.md).
     roslaunch artiplan_ros artiplan.launch object:=/path/object.json camera:=/path/camera.json
       domains:=/usr/share/artiplan/domains [scene:=...] [robot:=/path/baxter.urdf] ... -->
<launch>
  <arg name="object" doc="object description (JSON)"/>
  <arg name="camera" doc="camera description (JSON): pose on the table, intrinsics unless camera_info_topic is set"/>
  <arg name="domains" doc="directory holding articulated/*.pddl"/>
  <arg name="scene" default="" doc="scene JSON (table frame, arms); empty: the defaults"/>
  <arg name="robot" default="" doc="URDF path; empty: the robot's /robot_description"/>
  <arg name="model" default="conditional"/>
  <arg name="granularity" default="90"/>
  <arg name="engine" default="auto"/>
  <arg name="time_limit" default="60"/>
  <arg name="max_replans" default="3"/>
  <arg name="timeout" default="5" doc="seconds to wait for a topic, an action server or a gripper"/>
  <arg name="execution_margin" default="5" doc="seconds a trajectory may run beyond its duration"/>
  <arg name="image_topic" default="/cameras/head_camera/image"/>
  <arg name="camera_info_topic" default=""/>
  <arg name="report_directory" default=""/>

  <node name="artiplan_node" pkg="artiplan_ros" type="artiplan_node" output="screen" required="false">
    <param name="object" value="$(arg object)"/>
    <param name="camera" value="$(arg camera)"/>
    <param name="domains" value="$(arg domains)"/>
    <param name="scene" value="$(arg scene)"/>
    <param name="robot" value="$(arg robot)"/>
    <param name="model" value="$(arg model)"/>
    <param name="granularity" type="int" value="$(arg granularity)"/>
    <param name="engine" value="$(arg engine)"/>
    <param name="time_limit" type="double" value="$(arg time_limit)"/>
    <param name="max_replans" type="int" value="$(arg max_replans)"/>
    <param name="timeout" type="double" value="$(arg timeout)"/>
    <param name="execution_margin" type="double" value="$(arg execution_margin)"/>
    <param name="image_topic" value="$(arg image_topic)"/>
    <param name="camera_info_topic" value="$(arg camera_info_topic)"/>
    <param name="report_directory" value="$(arg report_directory)"/>
  </node>
</launch>
