<launch>
  <!-- The vision PC: the robot's model of the person (human_tree) and what would be the camera and
       the intention node - here their stand-in, the simulated person (human_script), who answers
       by voice on /hrc/audio. -->
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <node pkg="hrc_tree" type="task_tree" name="human_tree" output="screen" respawn="true" respawn_delay="1">
    <param name="agent" value="human"/>
    <param name="index" value="1"/>
    <param name="peers" value="robot"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="autostart" value="true"/>
  </node>
  <node pkg="hrc_tree" type="human_script" name="human_script" output="screen">
    <param name="tree" value="$(arg tree)"/>
    <param name="answers" value="voice"/>
  </node>
</launch>
