<launch>
  <!-- The collaboration's own nodes, the same on the real Baxter (tea_table_baxter.launch) and in
       simulation (tea_table_sim.launch): the robot's tree, the arm (pick_place, over Baxter's SDK
       API), and, with a person, the model of the person's tree, the robot's view of the person's
       hand (intention, on the Kinect's topics) and the spoken dialogue. Whatever serves /robot/*
       (the robot, or baxter_sim), the camera, the microphone and the calibration's tf come from
       the including launch file. -->
  <arg name="output" default="screen"/>          <!-- screen | log: where the nodes' logs go -->
  <arg name="object_poses_from" default="/baxter_sim"/>   <!-- the node whose /hrc/object_poses are believed -->
  <arg name="human" default="true"/>             <!-- false: the robot alone (no human tree, no intention, no dialogue) -->
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <arg name="pick_place" default="$(find hrc_tree)/config/pick_place.yaml"/>
  <arg name="rate" default="20"/>                <!-- Hz of the trees' ticks -->
  <arg name="camera_rate" default="15"/>         <!-- Hz of the Kinect's frames (the intention's timing) -->
  <arg name="asr" default="speech"/>             <!-- speech | topic | keyboard -->
  <arg name="tts" default="espeak"/>             <!-- espeak | none -->
  <arg name="view" default="false"/>             <!-- the live tree view in this terminal -->
  <arg name="report" default="false"/>           <!-- the progress log and summary; ends the run when done -->
  <arg name="run_name" default="paper"/>         <!-- the person, for the summary -->
  <arg name="out" default="$(env HOME)/.ros/hrc_tree_run"/>
  <arg name="max_time" default="300"/>           <!-- s before the report calls the run unfinished -->
  <arg name="record" default="false"/>
  <arg name="bag" default="$(arg out)/run"/>
  <arg name="record_topics" default="/hrc/robot/tree_status /hrc/human/tree_status /hrc/issue /hrc/resolution
       /hrc/dialogue /hrc/hand /hrc/object_poses /hrc/objects/cup/status /hrc/objects/teapot/status
       /hrc/objects/apple/status /hrc/objects/burger/status"/>

  <!-- [J] Who may publish what the trees and the dialogue believe (README "Security"). -->
  <rosparam if="$(arg human)" param="/hrc/agents">[robot, human]</rosparam>
  <rosparam unless="$(arg human)" param="/hrc/agents">[robot]</rosparam>
  <param name="/hrc/senders/issue" value="/robot_tree"/>
  <param name="/hrc/senders/object_status" value="/intention"/>
  <param name="/hrc/senders/resolution" value="/dialogue"/>
  <param name="/hrc/senders/object_poses" value="$(arg object_poses_from)"/>

  <!-- [J] respawn: these nodes come back and rebuild their state from the world, their peers and the
       arm (README "Faults"). -->
  <node pkg="hrc_tree" type="pick_place" name="pick_place" output="$(arg output)" respawn="true" respawn_delay="1">
    <param name="tree" value="$(arg tree)"/>
    <param name="config" value="$(arg pick_place)"/>
  </node>

  <node pkg="hrc_tree" type="task_tree" name="robot_tree" output="$(arg output)" respawn="true" respawn_delay="1">
    <param name="agent" value="robot"/>
    <param name="kind" value="robot"/>
    <param name="index" value="0"/>
    <param name="peers" value="$(eval 'human' if human else '')"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="autostart" value="true"/>
    <param name="server_timeout" value="60"/>
  </node>

  <group if="$(arg human)">
    <node pkg="hrc_tree" type="task_tree" name="human_tree" output="$(arg output)" respawn="true" respawn_delay="1">
      <param name="agent" value="human"/>
      <param name="kind" value="human"/>
      <param name="index" value="1"/>
      <param name="peers" value="robot"/>
      <param name="tree" value="$(arg tree)"/>
      <param name="rate" value="$(arg rate)"/>
      <param name="autostart" value="true"/>
    </node>

    <node pkg="hrc_tree" type="intention" name="intention" output="$(arg output)" respawn="true" respawn_delay="1">
      <param name="tree" value="$(arg tree)"/>
      <param name="frame_rate" value="$(arg camera_rate)"/>
    </node>

    <node pkg="hrc_tree" type="dialogue" name="dialogue" output="$(arg output)" respawn="true" respawn_delay="1">
      <param name="tree" value="$(arg tree)"/>
      <param name="tts" value="$(arg tts)"/>
      <param name="asr" value="$(arg asr)"/>
      <param name="late_issue" value="2.0"/>   <!-- [J] an open issue is published again every second -->
    </node>
  </group>

  <node if="$(arg view)" pkg="hrc_tree" type="tree_view" name="tree_view" output="screen"
        args="--tree $(arg tree)"/>
  <node if="$(arg report)" pkg="hrc_tree" type="run_report" name="run_report" output="screen" required="true">
    <param name="tree" value="$(arg tree)"/>
    <param name="out" value="$(arg out)"/>
    <param name="human" value="$(eval arg('run_name') if human else 'none')"/>
    <param name="max_time" value="$(arg max_time)"/>
  </node>
  <node if="$(arg record)" pkg="rosbag" type="record" name="record" args="-O $(arg bag).bag $(arg record_topics)"/>
</launch>
