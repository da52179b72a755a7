<launch>
  <!-- The paper's tea-table deployment on a real Baxter, with no simulator: the robot serves
       /robot/* and the IK service itself; a Kinect v1 on the openni driver gives
       /camera/rgb/image_color, /camera/depth_registered/image_raw and /camera/rgb/camera_info
       (kinect:=true starts openni_launch here, with registered depth); the person's answers come
       from this computer's sound card (the microphone node); the calibration places Baxter's base
       and the Kinect in the table frame (README: "On a real Baxter"). The collaboration's own nodes
       are collaboration.launch's, the same as in simulation.
         roslaunch hrc_tree tea_table_baxter.launch base_x:=-0.52 camera_x:=0.07 ... device:=USB -->
  <arg name="output" default="screen"/>
  <arg name="tree" default="$(find hrc_tree)/config/tea_table.yaml"/>
  <arg name="pick_place" default="$(find hrc_tree)/config/pick_place.yaml"/>
  <arg name="kinect" default="false"/>            <!-- true: start openni_launch (depth_registration) -->
  <arg name="camera_rate" default="30"/>          <!-- Hz of the Kinect's frames -->
  <arg name="microphone" default="true"/>         <!-- false: something else publishes /hrc/audio -->
  <arg name="device" default=""/>                 <!-- the sound card: "" the default, an index or a name part -->
  <arg name="chunk" default="0.1"/>               <!-- s of audio per hrc_tree/Audio message -->
  <arg name="gain" default="1.0"/>
  <arg name="tts" default="espeak"/>              <!-- espeak | none -->
  <arg name="view" default="false"/>
  <arg name="report" default="true"/>
  <arg name="out" default="$(env HOME)/.ros/hrc_tree_baxter"/>
  <arg name="max_time" default="600"/>
  <arg name="record" default="true"/>
  <arg name="object_tracker" default="/object_tracker"/>   <!-- the node of yours that publishes /hrc/object_poses -->
  <arg name="sim_time" default="false"/>          <!-- true only with baxter_sim standing in for the robot (a test) -->
  <!-- The calibration (launch/calibration.launch: base and the camera's optical frame in the table
       frame); the defaults are the simulated scene's. Measure yours. -->
  <arg name="base_x" default="-0.50"/>
  <arg name="base_y" default="0.0"/>
  <arg name="base_z" default="0.10"/>
  <arg name="base_yaw" default="0.0"/>
  <arg name="camera_x" default="0.05"/>
  <arg name="camera_y" default="0.95"/>
  <arg name="camera_z" default="1.35"/>
  <arg name="camera_qx" default="-0.106557"/>
  <arg name="camera_qy" default="0.938679"/>
  <arg name="camera_qz" default="-0.325822"/>
  <arg name="camera_qw" default="0.036987"/>

  <param name="/use_sim_time" value="$(arg sim_time)"/>

  <!-- [J] The arguments checked once: one line naming a bad one, then the launch ends (and it ends
       on any node's FATAL: launch_check). -->
  <param name="/hrc/launch_check" value="pending"/>
  <node pkg="hrc_tree" type="launch_check" name="launch_check" required="true" output="screen">
    <rosparam subst_value="true">
      args:
        tree: ["$(arg tree)", "tree"]
        pick_place: ["$(arg pick_place)", "file"]
        kinect: ["$(arg kinect)", "bool"]
        camera_rate: ["$(arg camera_rate)", "number > 0"]
        microphone: ["$(arg microphone)", "bool"]
        chunk: ["$(arg chunk)", "number > 0"]
        gain: ["$(arg gain)", "number > 0"]
        tts: ["$(arg tts)", "one of espeak none"]
        max_time: ["$(arg max_time)", "number > 0"]
        sim_time: ["$(arg sim_time)", "bool"]
        base_x: ["$(arg base_x)", "number"]
        base_y: ["$(arg base_y)", "number"]
        base_z: ["$(arg base_z)", "number"]
        base_yaw: ["$(arg base_yaw)", "number"]
        camera_x: ["$(arg camera_x)", "number"]
        camera_y: ["$(arg camera_y)", "number"]
        camera_z: ["$(arg camera_z)", "number"]
        camera_qx: ["$(arg camera_qx)", "number"]
        camera_qy: ["$(arg camera_qy)", "number"]
        camera_qz: ["$(arg camera_qz)", "number"]
        camera_qw: ["$(arg camera_qw)", "number"]
    </rosparam>
  </node>

  <include file="$(find hrc_tree)/launch/calibration.launch">
    <arg name="base_x" value="$(arg base_x)"/>
    <arg name="base_y" value="$(arg base_y)"/>
    <arg name="base_z" value="$(arg base_z)"/>
    <arg name="base_yaw" value="$(arg base_yaw)"/>
    <arg name="camera_x" value="$(arg camera_x)"/>
    <arg name="camera_y" value="$(arg camera_y)"/>
    <arg name="camera_z" value="$(arg camera_z)"/>
    <arg name="camera_qx" value="$(arg camera_qx)"/>
    <arg name="camera_qy" value="$(arg camera_qy)"/>
    <arg name="camera_qz" value="$(arg camera_qz)"/>
    <arg name="camera_qw" value="$(arg camera_qw)"/>
  </include>

  <include if="$(arg kinect)" file="$(find openni_launch)/launch/openni.launch">
    <arg name="depth_registration" value="true"/>
  </include>

  <node if="$(arg microphone)" pkg="hrc_tree" type="microphone" name="microphone" output="$(arg output)">
    <param name="device" value="$(arg device)"/>
    <param name="chunk" value="$(arg chunk)"/>
    <param name="gain" value="$(arg gain)"/>
  </node>

  <include file="$(find hrc_tree)/launch/collaboration.launch">
    <arg name="output" value="$(arg output)"/>
    <arg name="tree" value="$(arg tree)"/>
    <arg name="pick_place" value="$(arg pick_place)"/>
    <arg name="camera_rate" value="$(arg camera_rate)"/>
    <arg name="asr" value="speech"/>
    <arg name="tts" value="$(arg tts)"/>
    <arg name="view" value="$(arg view)"/>
    <arg name="report" value="$(arg report)"/>
    <arg name="run_name" value="baxter"/>
    <arg name="object_poses_from" value="$(arg object_tracker)"/>
    <arg name="out" value="$(arg out)"/>
    <arg name="max_time" value="$(arg max_time)"/>
    <arg name="record" value="$(arg record)"/>
  </include>
</launch>
