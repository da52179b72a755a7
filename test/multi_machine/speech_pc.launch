<launch>
  <!-- The speech PC: the dialogue node (the recogniser on /hrc/audio; printed speech). -->
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <node pkg="hrc_tree" type="dialogue" name="dialogue" output="screen" respawn="true" respawn_delay="1">
    <param name="tree" value="$(arg tree)"/>
    <param name="tts" value="none"/>
    <param name="asr" value="speech"/>
    <param name="late_issue" value="2.0"/>
  </node>
</launch>
