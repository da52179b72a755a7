<launch>
  <!-- The graph bench/pick_place.py measures: the simulated Baxter alone (no person, no camera) and
       the pick_place node over Baxter's SDK API. -->
  <arg name="real_time_factor" default="1.0"/>
  <include file="$(find hrc_tree)/launch/baxter_sim.launch">
    <arg name="human" value="none"/>
    <arg name="camera" value="false"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="output" value="log"/>
  </include>
  <node pkg="hrc_tree" type="pick_place" name="pick_place"/>
</launch>
