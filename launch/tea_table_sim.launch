<launch>
  <!-- The paper's tea-table run in simulation (§4, §5, Fig. 5): Baxter and the person in PyBullet
       (baxter_sim, which serves Baxter's own SDK API, and sim_human), and the collaboration's nodes
       exactly as on the real robot (collaboration.launch: the robot's tree, pick_place over the
       Baxter API, the model of the human's tree, the robot's view of the person's hand from the
       simulated Kinect, and the spoken dialogue: the person answers by voice, the recogniser
       decides). The robot knows the person only through the camera and the microphone. Everything
       runs on sim time.
         roslaunch hrc_tree tea_table_sim.launch                  (headless)
         roslaunch hrc_tree tea_table_sim.launch gui:=true view:=true
       human: paper (config/scenarios/paper.yaml) | random (seed:=N) | none (the robot alone). -->
  <arg name="gui" default="false"/>
  <arg name="output" default="screen"/>          <!-- screen | log: where the nodes' logs go -->
  <arg name="human" default="paper"/>
  <arg name="seed" default="0"/>
  <arg name="real_time_factor" default="1.0"/>   <!-- or max -->
  <arg name="camera_rate" default="15"/>
  <arg name="asr" default="speech"/>              <!-- speech | topic | keyboard -->
  <arg name="tts" default="none"/>                <!-- espeak | none -->
  <arg name="answers" default="$(eval 'topic' if asr == 'topic' else 'voice')"/>
  <arg name="view" default="false"/>              <!-- the live tree view in this terminal -->
  <arg name="report" default="false"/>            <!-- the progress log and summary; ends the run when done -->
  <arg name="out" default="$(env HOME)/.ros/hrc_tree_demo"/>
  <arg name="max_time" default="300"/>            <!-- s of sim time before the report calls the run unfinished -->
  <arg name="record" default="false"/>
  <arg name="bag" default="$(arg out)/run"/>
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <arg name="scenario" default="$(find hrc_tree)/config/scenarios/paper.yaml"/>
  <arg name="rate" default="20"/>
  <arg name="record_topics" default="/hrc/robot/tree_status /hrc/human/tree_status /hrc/issue /hrc/resolution
       /hrc/dialogue /hrc/hand /hrc/object_poses /hrc/objects/cup/status /hrc/objects/teapot/status
       /hrc/objects/apple/status /hrc/objects/burger/status /sim/human/action"/>

  <!-- [J] The arguments checked once: one line naming a bad one, then the launch ends (and it ends
       on any node's FATAL: launch_check). -->
  <param name="/hrc/launch_check" value="pending"/>
  <node pkg="hrc_tree" type="launch_check" name="launch_check" required="true" output="screen">
    <rosparam subst_value="true">
      args:
        human: ["$(arg human)", "one of paper random none"]
        seed: ["$(arg seed)", "int"]
        real_time_factor: ["$(arg real_time_factor)", "number > 0 or max"]
        camera_rate: ["$(arg camera_rate)", "number > 0"]
        asr: ["$(arg asr)", "one of speech topic keyboard"]
        tts: ["$(arg tts)", "one of espeak none"]
        answers: ["$(arg answers)", "one of voice topic resolution"]
        gui: ["$(arg gui)", "bool"]
        max_time: ["$(arg max_time)", "number > 0"]
        rate: ["$(arg rate)", "number > 0"]
        tree: ["$(arg tree)", "tree"]
        scenario: ["$(arg scenario)", "scenario"]
    </rosparam>
  </node>

  <include file="$(find hrc_tree)/launch/baxter_sim.launch">
    <arg name="check_args" value="false"/>   <!-- [J] checked above -->
    <arg name="wait_for_robots" value="true"/>   <!-- [J] the person starts with the robot -->
    <arg name="gui" value="$(arg gui)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="camera_rate" value="$(arg camera_rate)"/>
    <arg name="human" value="$(arg human)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="tree" value="$(arg tree)"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="answers" value="$(arg answers)"/>
    <arg name="start_after" value="2.0"/>
  </include>

  <include file="$(find hrc_tree)/launch/collaboration.launch">
    <arg name="output" value="$(arg output)"/>
    <arg name="human" value="$(eval human != 'none')"/>
    <arg name="run_name" value="$(arg human)"/>
    <arg name="tree" value="$(arg tree)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="camera_rate" value="$(arg camera_rate)"/>
    <arg name="asr" value="$(arg asr)"/>
    <arg name="tts" value="$(arg tts)"/>
    <arg name="view" value="$(arg view)"/>
    <arg name="report" value="$(arg report)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="max_time" value="$(arg max_time)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="bag" value="$(arg bag)"/>
    <arg name="record_topics" value="$(arg record_topics)"/>
  </include>
</launch>
