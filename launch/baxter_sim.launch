<launch>
  <!-- The simulated tea-table deployment: Baxter, the table and objects, the person's hand and the
       Kinect (baxter_sim, which serves Baxter's own SDK API; the robot starts disabled), the
       calibration (calibration.launch: table -> base and table -> camera, the scene's values), and
       the simulated person (sim_human). Everything runs on sim time.
       roslaunch hrc_tree baxter_sim.launch gui:=false          (gui:=true opens PyBullet's window) -->
  <arg name="gui" default="false"/>
  <arg name="output" default="screen"/>          <!-- screen | log: where the nodes' logs go -->
  <arg name="scene" default="$(find hrc_tree)/config/scene.yaml"/>
  <arg name="real_time_factor" default="1.0"/>   <!-- or max: as fast as the machine can -->
  <arg name="camera" default="true"/>
  <arg name="camera_rate" default="15"/>
  <arg name="urdf" default=""/>                  <!-- "": an official baxter_description when found -->
  <arg name="human" default="paper"/>            <!-- paper | random | none -->
  <arg name="seed" default="0"/>
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <arg name="scenario" default="$(find hrc_tree)/config/scenarios/paper.yaml"/>
  <arg name="answers" default="resolution"/>     <!-- resolution | voice | topic -->
  <arg name="start_after" default="0"/>          <!-- s of sim time before the person starts -->
  <arg name="calibration" default="true"/>       <!-- false: the including launch publishes the calibration -->

  <param name="/use_sim_time" value="true"/>

  <include if="$(arg calibration)" file="$(find hrc_tree)/launch/calibration.launch"/>

  <node pkg="hrc_tree" type="baxter_sim" name="baxter_sim" output="$(arg output)" required="true">
    <param name="gui" value="$(arg gui)"/>
    <param name="scene" value="$(arg scene)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="camera" value="$(arg camera)"/>
    <param name="camera_rate" value="$(arg camera_rate)"/>
    <param name="urdf" value="$(arg urdf)"/>
  </node>

  <node unless="$(eval human == 'none')" pkg="hrc_tree" type="sim_human" name="sim_human" output="$(arg output)">
    <param name="tree" value="$(arg tree)"/>
    <param name="scene" value="$(arg scene)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="random" value="$(eval human == 'random')"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="answers" value="$(arg answers)"/>
    <param name="start_after" value="$(arg start_after)"/>
  </node>
</launch>
