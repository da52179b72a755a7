<launch>
  <!-- The graph bench/latency.py measures: the robot's tree, the human-model tree and a stand-in arm.
       No person and no dialogue: the bench plays both (ObjectStatus, Resolution) and starts and
       resets the trees through their ~start and ~reset services, so nothing starts by itself. -->
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <arg name="rate" default="20"/>

  <!-- The bench is the person's perception and the dialogue (hrc_tree.ros.checks). -->
  <param name="/hrc/senders/object_status" value="/latency_bench"/>
  <param name="/hrc/senders/resolution" value="/latency_bench"/>

  <node pkg="hrc_tree" type="fake_arm" name="fake_arm">
    <param name="tree" value="$(arg tree)"/>
  </node>

  <node pkg="hrc_tree" type="task_tree" name="robot_tree">
    <param name="agent" value="robot"/>
    <param name="kind" value="robot"/>
    <param name="index" value="0"/>
    <param name="peers" value="human"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="ee_frames" value="right_gripper"/>
    <param name="autostart" value="false"/>
    <param name="person" value=""/>   <!-- the bench's person is seen only while it measures: not careful -->
  </node>

  <node pkg="hrc_tree" type="task_tree" name="human_tree">
    <param name="agent" value="human"/>
    <param name="kind" value="human"/>
    <param name="index" value="1"/>
    <param name="peers" value="robot"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="autostart" value="false"/>
  </node>
</launch>
