cmake_minimum_required(VERSION 3.0.2)
project(hrc_tree)

find_package(catkin REQUIRED COMPONENTS
  actionlib_msgs
  geometry_msgs
  message_generation
  sensor_msgs
  std_msgs
  std_srvs
)

catkin_python_setup()

add_message_files(DIRECTORY msg FILES
  ArmState.msg
  Audio.msg
  DialogueEvent.msg
  Issue.msg
  NodeStatus.msg
  ObjectPoses.msg
  ObjectStatus.msg
  Resolution.msg
  TreeStatus.msg
)
add_action_files(DIRECTORY action FILES PickPlace.action)
generate_messages(DEPENDENCIES actionlib_msgs geometry_msgs std_msgs)

catkin_package(CATKIN_DEPENDS
  actionlib_msgs
  geometry_msgs
  message_runtime
  sensor_msgs
  std_msgs
  std_srvs
)

# Executables in scripts/: each one listed (catkin_lint cannot see through file(GLOB)).
catkin_install_python(PROGRAMS
  scripts/baxter_sim
  scripts/dialogue
  scripts/fake_arm
  scripts/human_script
  scripts/intention
  scripts/launch_check
  scripts/microphone
  scripts/pick_place
  scripts/run_report
  scripts/sim_human
  scripts/task_tree
  scripts/timeline
  scripts/tree_view
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY config launch urdf
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}
  PATTERN ".gitkeep" EXCLUDE)

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Every test/*.test file (zero is fine); CONFIGURE_DEPENDS (CMake >= 3.12)
  # makes catkin_make re-run cmake when that list changes.
  file(GLOB HRC_TREE_ROSTESTS CONFIGURE_DEPENDS test/*.test)
  foreach(t ${HRC_TREE_ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
