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
  <arg name="wait_for_robots" default="false"/>  <!-- [J] and only once the robot's tree runs -->

  <param name="/use_sim_time" value="true"/>

  <!-- [J] Alone, this launch checks its arguments once (one line naming a bad one, then it ends). -->
  <arg name="check_args" default="true"/>
  <group if="$(arg check_args)">
    <param name="/hrc/launch_check" value="pending"/>
    <node pkg="hrc_tree" type="launch_check" name="launch_check" required="true" output="screen">
      <rosparam subst_value="true">
        args:
          human: ["$(arg human)", "one of paper random none"]
          seed: ["$(arg seed)", "int"]
          real_time_factor: ["$(arg real_time_factor)", "number > 0 or max"]
          camera_rate: ["$(arg camera_rate)", "number > 0"]
          answers: ["$(arg answers)", "one of resolution voice topic"]
          start_after: ["$(arg start_after)", "number >= 0"]
          gui: ["$(arg gui)", "bool"]
          calibration: ["$(arg calibration)", "bool"]
          tree: ["$(arg tree)", "tree"]
          scenario: ["$(arg scenario)", "scenario"]
      </rosparam>
    </node>
  </group>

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
    <param name="wait_for_robots" value="$(arg wait_for_robots)"/>
  </node>
</launch>
