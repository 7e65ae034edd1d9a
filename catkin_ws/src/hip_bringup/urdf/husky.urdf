<?xml version="1.0"?>
<!-- A Clearpath Husky A200 as the simulator models it (husky_sim/physics.hpp): its
     chassis, wheels, and the camera and LiDAR where every world file mounts them
     (sim.camera.mount and pitch_deg, sim.lidar.mount). base_link is at wheel-axle
     height, as on a real Husky; base_footprint lies under it on the ground.
     Published dimensions: 990 x 670 x 390 mm overall, wheelbase 512 mm, 330 mm wheels,
     130 mm ground clearance. The wheels are fixed joints: nothing reports their
     angles, and robot_state_publisher publishes fixed joints without joint_states.
     test/test_urdf.py checks the sensor frames against the simulator's; a real
     Husky's husky_description may replace this file (robot.launch urdf:=false). No
     inertia: nothing simulates from this file (KDL refuses one on the root link). -->
<robot name="husky">
  <material name="husky_yellow"><color rgba="0.95 0.75 0.05 1"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1"/></material>
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>

  <link name="base_link">
    <!-- chassis: 0.987 x 0.571 x 0.248 m, its bottom 0.13 m above the ground -->
    <visual>
      <origin xyz="0 0 0.089"/>
      <geometry><box size="0.987 0.571 0.248"/></geometry>
      <material name="husky_yellow"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.089"/>
      <geometry><box size="0.987 0.571 0.248"/></geometry>
    </collision>
  </link>

  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_footprint"/>
    <origin xyz="0 0 -0.165"/>
  </joint>

  <!-- the top plate and the mast the LiDAR sits on -->
  <link name="top_plate_link">
    <visual>
      <origin xyz="0 0 0.005"/>
      <geometry><box size="0.79 0.57 0.01"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="top_plate_joint" type="fixed">
    <parent link="base_link"/>
    <child link="top_plate_link"/>
    <origin xyz="0 0 0.213"/>
  </joint>
  <link name="mast_link">
    <visual>
      <origin xyz="0 0 0.25"/>
      <geometry><cylinder radius="0.03" length="0.5"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="mast_joint" type="fixed">
    <parent link="top_plate_link"/>
    <child link="mast_link"/>
    <origin xyz="0 0 0.01"/>
  </joint>

  <!-- wheels: 0.165 m radius, wheelbase 0.512 m, track 0.571 m -->
  <link name="front_left_wheel_link">
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.165" length="0.1143"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="front_left_wheel" type="fixed">
    <parent link="base_link"/>
    <child link="front_left_wheel_link"/>
    <origin xyz="0.256 0.2855 0"/>
  </joint>
  <link name="front_right_wheel_link">
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.165" length="0.1143"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="front_right_wheel" type="fixed">
    <parent link="base_link"/>
    <child link="front_right_wheel_link"/>
    <origin xyz="0.256 -0.2855 0"/>
  </joint>
  <link name="rear_left_wheel_link">
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.165" length="0.1143"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="rear_left_wheel" type="fixed">
    <parent link="base_link"/>
    <child link="rear_left_wheel_link"/>
    <origin xyz="-0.256 0.2855 0"/>
  </joint>
  <link name="rear_right_wheel_link">
    <visual>
      <origin rpy="1.5708 0 0"/>
      <geometry><cylinder radius="0.165" length="0.1143"/></geometry>
      <material name="black"/>
    </visual>
  </link>
  <joint name="rear_right_wheel" type="fixed">
    <parent link="base_link"/>
    <child link="rear_right_wheel_link"/>
    <origin xyz="-0.256 -0.2855 0"/>
  </joint>

  <!-- RGB-D camera: 0.3 m ahead, 0.55 m up, pitched 10 degrees down; its optical
       frame has z along the view, x right, y down (REP 103) -->
  <link name="camera_link">
    <visual>
      <geometry><box size="0.03 0.09 0.025"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="camera_joint" type="fixed">
    <parent link="base_link"/>
    <child link="camera_link"/>
    <origin xyz="0.3 0 0.55" rpy="0 0.174533 0"/>
  </joint>
  <link name="camera_optical"/>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/>
    <child link="camera_optical"/>
    <origin rpy="-1.570796 0 -1.570796"/>
  </joint>

  <!-- VLP-16 LiDAR on the mast, 0.75 m up -->
  <link name="lidar">
    <visual>
      <origin xyz="0 0 -0.036"/>
      <geometry><cylinder radius="0.0516" length="0.0717"/></geometry>
      <material name="grey"/>
    </visual>
  </link>
  <joint name="lidar_joint" type="fixed">
    <parent link="base_link"/>
    <child link="lidar"/>
    <origin xyz="0 0 0.75"/>
  </joint>
</robot>
