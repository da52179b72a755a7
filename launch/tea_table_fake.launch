<launch>
  <!-- The paper's tea-table run over ROS without a simulator: the robot's tree and the human-model
       tree, a stand-in arm (fake_arm) and a simulated person (human_script). Both trees start
       when they come up. Works from any directory: roslaunch hrc_tree tea_table_fake.launch -->
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <arg name="scenario" default="$(find hrc_tree)/config/scenarios/paper.yaml"/>
  <arg name="random" default="false"/>
  <arg name="seed" default="0"/>
  <arg name="rate" default="20"/>
  <arg name="config" default="$(find hrc_tree)/config/dry_run.yaml"/>
  <arg name="dialogue" default="false"/>  <!-- true: the dialogue node asks; the person answers by voice -->
  <arg name="dialogue_delay" default="0"/>  <!-- s before the dialogue node starts (a test: it comes up late) -->
  <arg name="tts" default="none"/>
  <arg name="asr" default="speech"/>
  <arg name="record" default="false"/>
  <!-- record:=true writes this graph's /hrc/* topics to <bag>.bag (replaced on each run), each from
       its first message: listed topics are subscribed at once, whereas a regex (-e '/hrc/.*') only
       finds a topic up to 1 s after it appears and loses the start of the run. With another tree,
       add its /hrc/objects/<object>/status topics to record_topics.
       Timing diagram: rosrun hrc_tree timeline <bag>.bag -->
  <arg name="bag" default="$(env HOME)/.ros/hrc_tree_tea_table"/>
  <arg name="record_topics" default="/hrc/robot/tree_status /hrc/human/tree_status /hrc/issue /hrc/resolution
       /hrc/dialogue /hrc/hand /hrc/object_poses /hrc/objects/cup/status /hrc/objects/teapot/status
       /hrc/objects/apple/status /hrc/objects/burger/status"/>

  <!-- [J] The arguments checked once: one line naming a bad one, then the launch ends (and it ends
       on any node's FATAL: launch_check). -->
  <param name="/hrc/launch_check" value="pending"/>
  <node pkg="hrc_tree" type="launch_check" name="launch_check" required="true" output="screen">
    <rosparam subst_value="true">
      args:
        tree: ["$(arg tree)", "tree"]
        scenario: ["$(arg scenario)", "scenario"]
        random: ["$(arg random)", "bool"]
        seed: ["$(arg seed)", "int"]
        rate: ["$(arg rate)", "number > 0"]
        config: ["$(arg config)", "file"]
        dialogue_delay: ["$(arg dialogue_delay)", "number >= 0"]
        tts: ["$(arg tts)", "one of espeak none"]
        asr: ["$(arg asr)", "one of speech topic keyboard"]
    </rosparam>
  </node>

  <!-- [J] Who may publish what the trees and the dialogue believe (README "Security"). -->
  <rosparam param="/hrc/agents">[robot, human]</rosparam>
  <param name="/hrc/senders/issue" value="/robot_tree"/>
  <param name="/hrc/senders/object_poses" value="/fake_arm"/>
  <param name="/hrc/senders/object_status" value="/human_script"/>
  <param name="/hrc/senders/resolution" value="$(eval '/dialogue' if arg('dialogue') else '/human_script')"/>

  <!-- [J] respawn: these nodes come back and rebuild their state from the world and their peers
       (README "Faults"); human_script is the person and is not restarted. -->
  <node pkg="hrc_tree" type="fake_arm" name="fake_arm" output="screen" respawn="true" respawn_delay="1">
    <param name="tree" value="$(arg tree)"/>
    <param name="config" value="$(arg config)"/>
  </node>

  <node pkg="hrc_tree" type="task_tree" name="robot_tree" output="screen" respawn="true" respawn_delay="1">
    <param name="agent" value="robot"/>
    <param name="kind" value="robot"/>
    <param name="index" value="0"/>
    <param name="peers" value="human"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="ee_frames" value="right_gripper"/>
    <param name="autostart" value="true"/>
  </node>

  <node pkg="hrc_tree" type="task_tree" name="human_tree" output="screen" respawn="true" respawn_delay="1">
    <param name="agent" value="human"/>
    <param name="kind" value="human"/>
    <param name="index" value="1"/>
    <param name="peers" value="robot"/>
    <param name="tree" value="$(arg tree)"/>
    <param name="rate" value="$(arg rate)"/>
    <param name="autostart" value="true"/>
  </node>

  <node pkg="hrc_tree" type="human_script" name="human_script" output="screen">
    <param name="tree" value="$(arg tree)"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="random" value="$(arg random)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="config" value="$(arg config)"/>
    <param name="answers" value="$(eval 'voice' if arg('dialogue') else 'resolution')"/>
  </node>

  <node if="$(arg dialogue)" pkg="hrc_tree" type="dialogue" name="dialogue" output="screen"
        respawn="true" respawn_delay="1"
        launch-prefix="bash -c 'sleep $(arg dialogue_delay); exec &quot;$0&quot; &quot;$@&quot;'">
    <param name="tree" value="$(arg tree)"/>
    <param name="tts" value="$(arg tts)"/>
    <param name="asr" value="$(arg asr)"/>
    <param name="late_issue" value="2.0"/>   <!-- [J] an open issue is published again every second -->
  </node>

  <node if="$(arg record)" pkg="rosbag" type="record" name="record" args="-O $(arg bag).bag $(arg record_topics)"/>
</launch>
