<!-- KUKA LBR iiwa 14 R820, 7 joints, mesh-free. Written by tools/robot-models.py from published
     numbers (do not edit by hand: change the script's table and rerun it). Sources:
     - kinematics: KUKA's LBR iiwa 14 R820 dimensions (0.36, 0.42, 0.40, 0.126 m), split at the
       joint frames of RobotLocomotion/drake, manipulation/models/iiwa_description/urdf/
       iiwa14_no_collision.urdf;
     - joint limits: KUKA's "LBR iiwa" brochure (ranges, maximum torques and velocities), as Drake's
       iiwa_description/README.md tabulates them;
     - masses, centres of mass, inertias of links 1-7: Drake's iiwa14_no_collision.urdf (KUKA publishes
       no link inertias; Drake's masses are adjusted from KUKA's CAD values).
     - The flange iiwa_flange is 0.045 m along link 7's z, with link 7's axes.
     Left out on purpose: meshes, joint damping and friction, armature and the base's inertia (it
     does not move), so that H and h are the rigid links only and the URDF (KDL) and the MJCF
     (MuJoCo) are the same equations.
     The URDF twin: models/iiwa14.urdf; the site iiwa_flange is the flange (the URDF's tip
     link). The capsules are for looking only (no mass, no contacts). -->
<mujoco model="iiwa14">
  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>
  <default>
    <geom type="capsule" size="0.04" contype="0" conaffinity="0" rgba="0.9 0.9 0.9 1"/>
  </default>
  <worldbody>
    <body name="iiwa_link_1" pos="0 0 0.1575">
      <joint name="iiwa_joint_1" type="hinge" axis="0 0 1" range="-2.9670597283903604 2.9670597283903604"/>
      <inertial pos="0 -0.03 0.12" mass="5.76" diaginertia="0.033 0.0333 0.0123"/>
      <geom fromto="0 0 0 0 0 0.2025"/>
      <body name="iiwa_link_2" pos="0 0 0.2025" quat="0 0 0.7071067811865475 0.7071067811865476">
        <joint name="iiwa_joint_2" type="hinge" axis="0 0 1" range="-2.0943951023931953 2.0943951023931953"/>
        <inertial pos="0.0003 0.059 0.042" mass="6.35" diaginertia="0.0305 0.0304 0.011"/>
        <geom fromto="0 0 0 0 0.2045 0"/>
        <body name="iiwa_link_3" pos="0 0.2045 0" quat="0 0 0.7071067811865475 0.7071067811865476">
          <joint name="iiwa_joint_3" type="hinge" axis="0 0 1" range="-2.9670597283903604 2.9670597283903604"/>
          <inertial pos="0 0.03 0.13" mass="3.5" diaginertia="0.025 0.0238 0.0076"/>
          <geom fromto="0 0 0 0 0 0.2155"/>
          <body name="iiwa_link_4" pos="0 0 0.2155" quat="0.7071067811865476 0.7071067811865475 0 0">
            <joint name="iiwa_joint_4" type="hinge" axis="0 0 1" range="-2.0943951023931953 2.0943951023931953"/>
            <inertial pos="0 0.067 0.034" mass="3.5" diaginertia="0.017 0.0164 0.006"/>
            <geom fromto="0 0 0 0 0.1845 0"/>
            <body name="iiwa_link_5" pos="0 0.1845 0" quat="0 0 0.7071067811865476 0.7071067811865475">
              <joint name="iiwa_joint_5" type="hinge" axis="0 0 1" range="-2.9670597283903604 2.9670597283903604"/>
              <inertial pos="0.0001 0.021 0.076" mass="3.5" diaginertia="0.01 0.0087 0.00449"/>
              <geom fromto="0 0 0 0 0 0.2155"/>
              <body name="iiwa_link_6" pos="0 0 0.2155" quat="0.7071067811865476 0.7071067811865475 0 0">
                <joint name="iiwa_joint_6" type="hinge" axis="0 0 1" range="-2.0943951023931953 2.0943951023931953"/>
                <inertial pos="0 0.0006 0.0004" mass="1.8" diaginertia="0.0049 0.0047 0.0036"/>
                <geom fromto="0 0 0 0 0.081 0"/>
                <body name="iiwa_link_7" pos="0 0.081 0" quat="0 0 0.7071067811865476 0.7071067811865475">
                  <joint name="iiwa_joint_7" type="hinge" axis="0 0 1" range="-3.0543261909900767 3.0543261909900767"/>
                  <inertial pos="0 0 0.02" mass="1.2" diaginertia="0.001 0.001 0.001"/>
                  <geom fromto="0 0 0 0 0 0.045"/>
                  <site name="iiwa_flange" pos="0 0 0.045"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="iiwa_joint_1_motor" joint="iiwa_joint_1" ctrlrange="-320 320"/>
    <motor name="iiwa_joint_2_motor" joint="iiwa_joint_2" ctrlrange="-320 320"/>
    <motor name="iiwa_joint_3_motor" joint="iiwa_joint_3" ctrlrange="-176 176"/>
    <motor name="iiwa_joint_4_motor" joint="iiwa_joint_4" ctrlrange="-176 176"/>
    <motor name="iiwa_joint_5_motor" joint="iiwa_joint_5" ctrlrange="-110 110"/>
    <motor name="iiwa_joint_6_motor" joint="iiwa_joint_6" ctrlrange="-40 40"/>
    <motor name="iiwa_joint_7_motor" joint="iiwa_joint_7" ctrlrange="-40 40"/>
  </actuator>
</mujoco>
