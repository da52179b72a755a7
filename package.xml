<?xml version="1.0"?>
<package format="3">
  <name>hrc_tree</name>
  <version>0.1.0</version>
  <description>
    Human-robot collaborative hierarchical task execution with an
    activation-spreading architecture: THEN/AND/OR task trees shared by a
    robot and a human, human intention estimated from a camera, a spoken
    dialogue to resolve collisions over the same subtask, and a PyBullet
    simulation of a Baxter robot.
  </description>
  <maintainer email="hrc_tree@example.com">hrc_tree maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>actionlib_msgs</depend>
  <depend>std_srvs</depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>baxter_core_msgs</exec_depend>
  <exec_depend>cv_bridge</exec_depend>
  <exec_depend>message_filters</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>python3-pytest</test_depend>
</package>
