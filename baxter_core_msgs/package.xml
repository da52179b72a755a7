<?xml version="1.0"?>
<package format="3">
  <name>baxter_core_msgs</name>
  <version>1.2.0</version>
  <description>
    The messages and the service of Rethink Robotics' Baxter SDK API that hrc_tree uses
    (joint commands, endpoint and assembly state, the electric gripper, the head, the IK
    service), with Rethink's field lists and constants, so that their md5sums equal those of
    baxter_common 1.2.0. hrc_tree builds this package only when no baxter_core_msgs is on the
    package path: a lab's Baxter SDK workspace wins.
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
</package>
