<?xml version="1.0"?>
<!-- Universal Robots UR5e, 6 joints, mesh-free. Written by tools/robot-models.py from published
     numbers (do not edit by hand: change the script's table and rerun it). Sources:
     - kinematics (standard DH d, a, alpha), masses, centres of mass: Universal Robots, "DH parameters
       for calculations of kinematics and dynamics" (universal-robots.com support article), UR5e;
     - inertia tensors about the centres of mass: UniversalRobots/Universal_Robots_ROS2_Description,
       config/ur5e/physical_parameters.yaml, turned into these link frames;
     - joint limits (position, velocity, torque): the same repository's config/ur5e/joint_limits.yaml
       (from the UR5e user manual and UR's "Max. joint torques" article).
     - Link i's frame is DH frame i-1 turned by q_i; the flange tool0 is DH frame 6.
     Left out on purpose: meshes, joint damping and friction, armature and the base's inertia (it
     does not move), so that H and h are the rigid links only and the URDF (KDL) and the MJCF
     (MuJoCo) are the same equations.
     The MJCF twin: models/ur5e.xml; the tip link tool0 is the flange. -->
<robot name="ur5e">
  <link name="base_link"/>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 0.13689" rpy="0 0 0"/>
      <mass value="3.761"/>
      <inertia ixx="0.0070021" iyy="0.00657286" izz="0.00648091" ixy="1.053e-05" ixz="7.3e-07" iyz="-0.00049994"/>
    </inertial>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.1625" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.058"/>
      <inertia ixx="0.01505885" iyy="0.33388086" izz="0.33247207" ixy="-5.4e-05" ixz="5.63e-06" iyz="-1.81e-06"/>
    </inertial>
  </link>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.2422 0 0.0265" rpy="0 0 0"/>
      <mass value="2.846"/>
      <inertia ixx="0.00399632" iyy="0.07879254" izz="0.0784851" ixy="-1.365e-05" ixz="0.00137272" iyz="-6.6e-06"/>
    </inertial>
  </link>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 0.1315" rpy="0 0 0"/>
      <mass value="1.37"/>
      <inertia ixx="0.00165491" iyy="0.00126279" izz="0.00135962" ixy="4.38e-06" ixz="-2.82e-06" iyz="-0.00010157"/>
    </inertial>
  </link>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.1333" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 0.0979" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.00135617" iyy="0.00096614" izz="0.00127827" ixy="4.44e-06" ixz="2.74e-06" iyz="5.048e-05"/>
    </inertial>
  </link>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.0997" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 0.098441" rpy="0 0 0"/>
      <mass value="0.365"/>
      <inertia ixx="0.00018694" iyy="0.00018908" izz="0.00025756" ixy="6e-08" ixz="-1.7e-07" iyz="-9.2e-07"/>
    </inertial>
  </link>
  <joint name="tool0_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.0996" rpy="0 0 0"/>
  </joint>
  <link name="tool0"/>
</robot>
