<launch>
  <!-- The deployment's calibration: where Baxter's `base` frame and the Kinect's optical frame are in
       the table frame (the table top's centre, x from the robot towards the person, z up; metres,
       radians), as two static transforms on /tf_static (tf2_ros's static_transform_publisher). The
       robot's own frames (base and its links) come from the robot: robot_state_publisher on a real Baxter, baxter_sim in simulation.
       The defaults are config/scene.yaml's (robot/base, robot/yaw; camera/eye looking at
       camera/target), which the simulator renders; test/unit/test_calibration.py checks that they agree.
       On a real robot, measure them and pass them in:
         roslaunch hrc_tree calibration.launch base_x:=-0.52 base_yaw:=0.02 camera_x:=... -->
  <arg name="table_frame" default="table"/>
  <arg name="base_frame" default="base"/>                         <!-- Baxter's root link -->
  <arg name="camera_frame" default="camera_rgb_optical_frame"/>   <!-- the Kinect's (openni) colour optical frame -->

  <!-- base in the table frame: position (m) and yaw about z (rad) -->
  <arg name="base_x" default="-0.50"/>
  <arg name="base_y" default="0.0"/>
  <arg name="base_z" default="0.10"/>
  <arg name="base_yaw" default="0.0"/>

  <!-- the camera's optical frame (x right, y down, z forward) in the table frame: position (m) and
       orientation as a quaternion (x y z w) -->
  <arg name="camera_x" default="0.05"/>
  <arg name="camera_y" default="0.95"/>
  <arg name="camera_z" default="1.35"/>
  <arg name="camera_qx" default="-0.106557"/>
  <arg name="camera_qy" default="0.938679"/>
  <arg name="camera_qz" default="-0.325822"/>
  <arg name="camera_qw" default="0.036987"/>

  <node pkg="tf2_ros" type="static_transform_publisher" name="table_to_base"
        args="$(arg base_x) $(arg base_y) $(arg base_z) $(arg base_yaw) 0 0 $(arg table_frame) $(arg base_frame)"/>
  <node pkg="tf2_ros" type="static_transform_publisher" name="table_to_camera"
        args="$(arg camera_x) $(arg camera_y) $(arg camera_z) $(arg camera_qx) $(arg camera_qy) $(arg camera_qz)
              $(arg camera_qw) $(arg table_frame) $(arg camera_frame)"/>
</launch>
