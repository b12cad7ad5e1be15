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
     The URDF twin: models/ur5e.urdf; the site tool0 is the flange (the URDF's tip
     link). The capsules are for looking only (no mass, no contacts). -->
<mujoco model="ur5e">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <default>
    <geom type="capsule" size="0.04" contype="0" conaffinity="0" rgba="0.9 0.9 0.9 1"/>
  </default>
  <worldbody>
    <body name="shoulder_link" pos="0 0 0">
      <joint name="shoulder_pan_joint" type="hinge" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
      <inertial pos="0 -0.00193 0.13689" mass="3.761" fullinertia="0.0070021 0.00657286 0.00648091 1.053e-05 7.3e-07 -0.00049994"/>
      <geom fromto="0 0 0 0 0 0.1625"/>
      <body name="upper_arm_link" pos="0 0 0.1625" quat="0.7071067811865476 0.7071067811865475 0 0">
        <joint name="shoulder_lift_joint" type="hinge" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
        <inertial pos="-0.2125 0 0.11336" mass="8.058" fullinertia="0.01505885 0.33388086 0.33247207 -5.4e-05 5.63e-06 -1.81e-06"/>
        <geom fromto="0 0 0 -0.425 0 0"/>
        <body name="forearm_link" pos="-0.425 0 0">
          <joint name="elbow_joint" type="hinge" axis="0 0 1" range="-3.141592653589793 3.141592653589793"/>
          <inertial pos="-0.2422 0 0.0265" mass="2.846" fullinertia="0.00399632 0.07879254 0.0784851 -1.365e-05 0.00137272 -6.6e-06"/>
          <geom fromto="0 0 0 -0.3922 0 0"/>
          <body name="wrist_1_link" pos="-0.3922 0 0">
            <joint name="wrist_1_joint" type="hinge" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
            <inertial pos="0 -0.01634 0.1315" mass="1.37" fullinertia="0.00165491 0.00126279 0.00135962 4.38e-06 -2.82e-06 -0.00010157"/>
            <geom fromto="0 0 0 0 0 0.1333"/>
            <body name="wrist_2_link" pos="0 0 0.1333" quat="0.7071067811865476 0.7071067811865475 0 0">
              <joint name="wrist_2_joint" type="hinge" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
              <inertial pos="0 0.01634 0.0979" mass="1.3" fullinertia="0.00135617 0.00096614 0.00127827 4.44e-06 2.74e-06 5.048e-05"/>
              <geom fromto="0 0 0 0 0 0.0997"/>
              <body name="wrist_3_link" pos="0 0 0.0997" quat="0.7071067811865476 -0.7071067811865475 0 0">
                <joint name="wrist_3_joint" type="hinge" axis="0 0 1" range="-6.283185307179586 6.283185307179586"/>
                <inertial pos="0 0 0.098441" mass="0.365" fullinertia="0.00018694 0.00018908 0.00025756 6e-08 -1.7e-07 -9.2e-07"/>
                <geom fromto="0 0 0 0 0 0.0996"/>
                <site name="tool0" pos="0 0 0.0996"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="shoulder_pan_joint_motor" joint="shoulder_pan_joint" ctrlrange="-150 150"/>
    <motor name="shoulder_lift_joint_motor" joint="shoulder_lift_joint" ctrlrange="-150 150"/>
    <motor name="elbow_joint_motor" joint="elbow_joint" ctrlrange="-150 150"/>
    <motor name="wrist_1_joint_motor" joint="wrist_1_joint" ctrlrange="-28 28"/>
    <motor name="wrist_2_joint_motor" joint="wrist_2_joint" ctrlrange="-28 28"/>
    <motor name="wrist_3_joint_motor" joint="wrist_3_joint" ctrlrange="-28 28"/>
  </actuator>
</mujoco>
