cmake_minimum_required(VERSION 3.0.2)
project(baxter_core_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation sensor_msgs std_msgs)

add_message_files(DIRECTORY msg FILES
  AssemblyState.msg
  EndEffectorCommand.msg
  EndEffectorProperties.msg
  EndEffectorState.msg
  EndpointState.msg
  HeadPanCommand.msg
  HeadState.msg
  JointCommand.msg
)
add_service_files(DIRECTORY srv FILES SolvePositionIK.srv)
generate_messages(DEPENDENCIES geometry_msgs sensor_msgs std_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime sensor_msgs std_msgs)
