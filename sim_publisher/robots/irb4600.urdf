<?xml version="1.0"?>
<!--
  ABB IRB 4600-40/2.55 with a camera + pen tool, written for vpf (no meshes: vpf only needs
  kinematics and mass properties).

  Sources:
  [DS]  ABB product specification / data sheet IRB 4600, variant -40/2.55:
        axis positions 175 / 495 / 1095 / 175 / 1270 / 135 mm, reach 2.55 m, payload 40 kg,
        robot mass 435 kg, axis working ranges and maximum axis speeds.
  [ROSI] Cross-check: ROS-Industrial abb_irb4600_support (irb4600_40_255) uses the same joint
        offsets, axis directions and zero pose.
  [est] Our estimates: ABB publishes no per-link masses, inertias or axis torques. Masses are
        split to sum to 435 kg; inertias are boxes/cylinders of the link's rough envelope;
        efforts are about twice the worst-case static gravity load with the 40 kg payload
        at full reach (A2 ≈ 3.3 kN·m), which is the order of magnitude of the real gearboxes.

  Convention (ABB's own, so joint values read like the FlexPendant): base frame at the
  foot's centre, z up, x forward. q = 0: upper arm vertical, forearm horizontal along +x,
  flange facing +x. Positive A2 tilts the upper arm forward, positive A3 tilts the forearm
  down, positive A5 tilts the flange down.
  Frames: each link frame sits on its joint axis; link_6 is at the flange face.
  flange: z out of the flange (ISO 9409), x pointing down at q = 0 (ROS-I tool0).
  tcp:    camera optical centre / pen tip, tool length along flange z (joint "tool").
-->
<robot name="irb4600">
  <!-- [est] foundation plate, A1 gearbox and motor: fixed, mass only for completeness -->
  <link name="base_link">
    <inertial>
      <origin xyz="-0.05 0 0.12" rpy="0 0 0"/>
      <mass value="123.0"/>
      <inertia ixx="4.6" ixy="0" ixz="0" iyy="5.9" iyz="0" izz="8.7"/>
    </inertial>
  </link>

  <!-- [est] rotating frame (swing housing) with the A2 and A3 motors -->
  <link name="link_1">
    <inertial>
      <origin xyz="0.03 0 0.33" rpy="0 0 0"/>
      <mass value="105.0"/>
      <inertia ixx="3.6" ixy="0" ixz="0" iyy="3.6" iyz="0" izz="4.4"/>
    </inertial>
  </link>
  <!-- [DS] A1: ±180°, 175°/s -->
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" velocity="3.0543" effort="4000"/>
  </joint>

  <!-- [est] upper arm, 1.095 m along z, with the balancing spring -->
  <link name="link_2">
    <inertial>
      <origin xyz="0 0 0.50" rpy="0 0 0"/>
      <mass value="80.0"/>
      <inertia ixx="10.2" ixy="0" ixz="0" iyy="10.0" iyz="0" izz="1.0"/>
    </inertial>
  </link>
  <!-- [DS] A2 at 175 mm forward, 495 mm up; −90°…+150°, 175°/s -->
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.175 0 0.495" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5708" upper="2.61799" velocity="3.0543" effort="7000"/>
  </joint>

  <!-- [est] elbow housing: A4–A6 motors sit behind A3 and counterbalance the forearm -->
  <link name="link_3">
    <inertial>
      <origin xyz="-0.05 0 0.15" rpy="0 0 0"/>
      <mass value="75.0"/>
      <inertia ixx="1.8" ixy="0" ixz="0" iyy="2.6" iyz="0" izz="2.3"/>
    </inertial>
  </link>
  <!-- [DS] A3 1095 mm above A2; −180°…+75°, 175°/s -->
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0 0 1.095" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="1.309" velocity="3.0543" effort="2500"/>
  </joint>

  <!-- [est] forearm tube, 1.27 m along x -->
  <link name="link_4">
    <inertial>
      <origin xyz="0.65 0 0" rpy="0 0 0"/>
      <mass value="35.0"/>
      <inertia ixx="0.18" ixy="0" ixz="0" iyy="4.3" iyz="0" izz="4.3"/>
    </inertial>
  </link>
  <!-- [DS] forearm axis 175 mm above A3; A4 ±400°, 250°/s -->
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.175" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.98132" upper="6.98132" velocity="4.3633" effort="400"/>
  </joint>

  <!-- [est] wrist housing -->
  <link name="link_5">
    <inertial>
      <origin xyz="0.05 0 0" rpy="0 0 0"/>
      <mass value="15.0"/>
      <inertia ixx="0.10" ixy="0" ixz="0" iyy="0.10" iyz="0" izz="0.10"/>
    </inertial>
  </link>
  <!-- [DS] A5 1270 mm along the forearm; −125°…+120°, 250°/s -->
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="1.270 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.18166" upper="2.0944" velocity="4.3633" effort="400"/>
  </joint>

  <!-- [est] flange disc -->
  <link name="link_6">
    <inertial>
      <origin xyz="-0.015 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.0064" ixy="0" ixz="0" iyy="0.0034" iyz="0" izz="0.0034"/>
    </inertial>
  </link>
  <!-- [DS] flange 135 mm beyond A5; A6 ±400°, 360°/s -->
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.135 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-6.98132" upper="6.98132" velocity="6.2832" effort="200"/>
  </joint>

  <!-- Mounting flange: z out of the flange, x down at q = 0 (ROS-I tool0 convention). -->
  <link name="flange"/>
  <joint name="flange_mount" type="fixed">
    <parent link="link_6"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>

  <!-- [ours] camera + pen tool: 0.4 kg, 0.10 m long; the TCP is its tip (camera centre).
       tcp axes = camera optical frame: z along the view, x image right, y image down.
       The camera is mounted with image-up along the flange's +x (ISO 9409 locating pin):
       rpy yaw −90°. So A6 = 0 when image-up points along the arm's reach, and A6 has its
       whole range (≈ ±1 turn) either way for a path that winds the camera round. -->
  <link name="tcp">
    <inertial>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.00042" ixy="0" ixz="0" iyy="0.00042" iyz="0" izz="0.00018"/>
    </inertial>
  </link>
  <joint name="tool" type="fixed">
    <parent link="flange"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.10" rpy="0 0 -1.5707963267948966"/>
  </joint>
</robot>
