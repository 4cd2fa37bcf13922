# control_msgs/GripperCommand, ROS 1 line. Baxter's gripper_action server reads position in percent (0 closed, 100 open).
float64 position
float64 max_effort
