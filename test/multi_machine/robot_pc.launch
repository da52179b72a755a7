<launch>
  <!-- The robot PC of the multi-machine test (test/system/test_multi_machine.py): it runs the master
       (roscore, started first), the robot's tree and the arm. Who may publish what is set here,
       on the master's host, before the other PCs start. -->
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <rosparam param="/hrc/agents">[robot, human]</rosparam>
  <param name="/hrc/senders/issue" value="/robot_tree"/>
  <param name="/hrc/senders/object_poses" value="/fake_arm"/>
  <param name="/hrc/senders/object_status" value="/human_script"/>
  <param name="/hrc/senders/resolution" value="/dialogue"/>
  <node pkg="hrc_tree" type="fake_arm" name="fake_arm" output="screen" respawn="true" respawn_delay="1">
    <param name="tree" value="$(arg tree)"/>
  </node>
  <node pkg="hrc_tree" type="task_tree" name="robot_tree" output="screen" respawn="true" respawn_delay="1">
    <param name="agent" value="robot"/>
    <param name="peers" value="human"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="ee_frames" value="right_gripper"/>
    <param name="autostart" value="true"/>
  </node>
</launch>
