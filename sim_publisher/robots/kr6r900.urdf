<?xml version="1.0"?>
<!--
  KUKA KR 6 R900 sixx (KR AGILUS) with a camera + pen tool, written for vpf (no meshes: vpf
  only needs kinematics and mass properties).

  Sources:
  [DS]  KUKA data sheet / specification KR AGILUS sixx, KR 6 R900 sixx: A1→A2 25 mm and
        400 mm, A2→A3 455 mm, A3→A4 35 mm, A4→A5 420 mm, A5→flange 80 mm; reach 901.5 mm,
        payload 6 kg, robot mass 52 kg; axis ranges and maximum speeds.
  [ROSI] Cross-check: ROS-Industrial kuka_kr6_support (kr6r900sixx) has the same offsets and
        the same axis directions (A1, A4, A6 turn about −z / −x).
  [est] Our estimates: KUKA publishes no per-link masses, inertias or gear torques. Masses are
        split to sum to 52 kg; inertias are boxes/cylinders of the link's rough envelope;
        efforts are about twice the worst-case static gravity load with the 6 kg payload at
        full reach (A2 ≈ 180 N·m).

  Convention (KUKA's own, so joint values read like the smartPAD): base frame at the foot's
  centre, z up, x forward. q = 0: upper arm AND forearm horizontal along +x (arm stretched
  forward); KUKA's usual home is (0, −90°, +90°, 0, 0, 0) = upper arm up, forearm forward.
  Positive A1 turns clockwise seen from above (axis −z); negative A2 raises the upper arm;
  positive A3 and A5 tilt down; A4 and A6 turn about −x.
  Frames: each link frame sits on its joint axis; link_6 is at the flange face.
  flange: z out of the flange (ISO 9409), x pointing down at q = 0 (ROS-I tool0).
  tcp:    camera optical centre / pen tip, tool length along flange z (joint "tool").
-->
<robot name="kr6r900">
  <!-- [est] base frame with the A1 motor: fixed -->
  <link name="base_link">
    <inertial>
      <origin xyz="-0.02 0 0.08" rpy="0 0 0"/>
      <mass value="13.0"/>
      <inertia ixx="0.154" ixy="0" ixz="0" iyy="0.154" iyz="0" izz="0.222"/>
    </inertial>
  </link>

  <!-- [est] rotating column with the A2 and A3 motors -->
  <link name="link_1">
    <inertial>
      <origin xyz="0.01 0 0.28" rpy="0 0 0"/>
      <mass value="13.0"/>
      <inertia ixx="0.120" ixy="0" ixz="0" iyy="0.135" iyz="0" izz="0.120"/>
    </inertial>
  </link>
  <!-- [DS] A1: ±170°, 360°/s -->
  <joint name="joint_1" type="revolute">
    <parent link="base_link"/>
    <child link="link_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.96706" upper="2.96706" velocity="6.2832" effort="300"/>
  </joint>

  <!-- [est] upper arm, 455 mm along x at q = 0 -->
  <link name="link_2">
    <inertial>
      <origin xyz="0.21 0 0" rpy="0 0 0"/>
      <mass value="11.0"/>
      <inertia ixx="0.034" ixy="0" ixz="0" iyy="0.250" iyz="0" izz="0.242"/>
    </inertial>
  </link>
  <!-- [DS] A2 25 mm forward, 400 mm up; −190°…+45°, 300°/s -->
  <joint name="joint_2" type="revolute">
    <parent link="link_1"/>
    <child link="link_2"/>
    <origin xyz="0.025 0 0.400" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.31613" upper="0.785398" velocity="5.2360" effort="400"/>
  </joint>

  <!-- [est] elbow housing with the A4 motor -->
  <link name="link_3">
    <inertial>
      <origin xyz="0.02 0 0.03" rpy="0 0 0"/>
      <mass value="7.0"/>
      <inertia ixx="0.047" ixy="0" ixz="0" iyy="0.047" iyz="0" izz="0.047"/>
    </inertial>
  </link>
  <!-- [DS] A3 455 mm along the upper arm; −120°…+156°, 360°/s -->
  <joint name="joint_3" type="revolute">
    <parent link="link_2"/>
    <child link="link_3"/>
    <origin xyz="0.455 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.72271" velocity="6.2832" effort="150"/>
  </joint>

  <!-- [est] forearm, 420 mm along x -->
  <link name="link_4">
    <inertial>
      <origin xyz="0.20 0 0" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.0063" ixy="0" ixz="0" iyy="0.054" iyz="0" izz="0.054"/>
    </inertial>
  </link>
  <!-- [DS] forearm axis 35 mm above A3; A4 ±185°, 381°/s -->
  <joint name="joint_4" type="revolute">
    <parent link="link_3"/>
    <child link="link_4"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-3.22886" upper="3.22886" velocity="6.6497" effort="30"/>
  </joint>

  <!-- [est] wrist housing -->
  <link name="link_5">
    <inertial>
      <origin xyz="0.03 0 0" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.0042" ixy="0" ixz="0" iyy="0.0042" iyz="0" izz="0.0042"/>
    </inertial>
  </link>
  <!-- [DS] A5 420 mm along the forearm; ±120°, 388°/s -->
  <joint name="joint_5" type="revolute">
    <parent link="link_4"/>
    <child link="link_5"/>
    <origin xyz="0.420 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" velocity="6.7719" effort="30"/>
  </joint>

  <!-- [est] flange disc -->
  <link name="link_6">
    <inertial>
      <origin xyz="-0.008 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.00040" ixy="0" ixz="0" iyy="0.00022" iyz="0" izz="0.00022"/>
    </inertial>
  </link>
  <!-- [DS] flange 80 mm beyond A5; A6 ±350°, 615°/s -->
  <joint name="joint_6" type="revolute">
    <parent link="link_5"/>
    <child link="link_6"/>
    <origin xyz="0.080 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-6.10865" upper="6.10865" velocity="10.7338" effort="15"/>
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
