<!-- Franka Emika Panda, 7 joints, without hand, mesh-free. Sources of every number:
     - kinematics (joint origins and axes) and the flange panda_link8, 0.107 m along link 7's z:
       frankaemika/franka_ros, franka_description/robots/common/franka_arm.xacro;
     - joint limits (position, velocity, torque): franka_description/robots/panda/joint_limits.yaml;
     - masses, centres of mass and inertias of links 1-7: franka_description/robots/common/inertial.yaml,
       the identification of C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano, A. De Luca,
       "Dynamic Identification of the Franka Emika Panda Robot With Retrieval of Feasible
       Parameters Using Penalty-Based Optimization", IEEE RA-L 4(4), 2019 (not Franka's
       official values). Link 0 (the base) does not move: its inertia is left out.
     Left out on purpose: the hand, meshes, joint damping and friction (franka_arm.xacro's
     damping 0.003 is not an identified value) and armature, so that H and h are the rigid
     links only and the URDF (KDL) and MJCF (MuJoCo) models are the same equations.
     The URDF twin: models/panda.urdf; the site panda_link8 is its tip link. The capsules are for
     looking only (no mass: the inertials are explicit; no contacts). Loads in MuJoCo 2.2.2
     (no integrator keyword). -->
<mujoco model="panda">
  <compiler angle="radian" inertiafromgeom="false"/>
  <default>
    <geom type="capsule" size="0.04" contype="0" conaffinity="0" rgba="0.9 0.9 0.9 1"/>
  </default>
  <worldbody>
    <body name="panda_link1" pos="0 0 0.333">
      <joint name="panda_joint1" type="hinge" axis="0 0 1" range="-2.8973 2.8973" limited="true"/>
      <inertial pos="0.003875 0.002081 -0.04762" mass="4.970684" fullinertia="0.70337 0.70661 0.009117 -0.000139 0.006772 0.019169"/>
      <geom type="sphere" size="0.06"/>
      <body name="panda_link2" pos="0 0 0" quat="0.7071067811865476 -0.7071067811865475 0 0">
        <joint name="panda_joint2" type="hinge" axis="0 0 1" range="-1.7628 1.7628" limited="true"/>
        <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926" fullinertia="0.007962 0.02811 0.025995 -0.003925 0.010254 0.000704"/>
        <geom fromto="0 0 0 0 -0.316 0"/>
        <body name="panda_link3" pos="0 -0.316 0" quat="0.7071067811865476 0.7071067811865475 0 0">
          <joint name="panda_joint3" type="hinge" axis="0 0 1" range="-2.8973 2.8973" limited="true"/>
          <inertial pos="2.7518e-02 3.9252e-02 -6.6502e-02" mass="3.228604" fullinertia="0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805"/>
          <geom fromto="0 0 0 0.0825 0 0"/>
          <body name="panda_link4" pos="0.0825 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
            <joint name="panda_joint4" type="hinge" axis="0 0 1" range="-3.0718 -0.0698" limited="true"/>
            <inertial pos="-5.317e-02 1.04419e-01 2.7454e-02" mass="3.587895" fullinertia="0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641"/>
            <geom fromto="0 0 0 -0.0825 0.384 0"/>
            <body name="panda_link5" pos="-0.0825 0.384 0" quat="0.7071067811865476 -0.7071067811865475 0 0">
              <joint name="panda_joint5" type="hinge" axis="0 0 1" range="-2.8973 2.8973" limited="true"/>
              <inertial pos="-1.1953e-02 4.1065e-02 -3.8437e-02" mass="1.225946" fullinertia="0.035549 0.029474 0.008627 -0.002117 -0.004037 0.000229"/>
              <geom type="sphere" size="0.06"/>
              <body name="panda_link6" pos="0 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
                <joint name="panda_joint6" type="hinge" axis="0 0 1" range="-0.0175 3.7525" limited="true"/>
                <inertial pos="6.0149e-02 -1.4117e-02 -1.0517e-02" mass="1.666555" fullinertia="0.001964 0.004354 0.005433 0.000109 -0.001158 0.000341"/>
                <geom fromto="0 0 0 0.088 0 0"/>
                <body name="panda_link7" pos="0.088 0 0" quat="0.7071067811865476 0.7071067811865475 0 0">
                  <joint name="panda_joint7" type="hinge" axis="0 0 1" range="-2.8973 2.8973" limited="true"/>
                  <inertial pos="1.0517e-02 -4.252e-03 6.1597e-02" mass="0.735522" fullinertia="0.012516 0.010027 0.004815 -0.000428 -0.001196 -0.000741"/>
                  <geom fromto="0 0 0 0 0 0.107"/>
                  <site name="panda_link8" pos="0 0 0.107"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="panda_joint1_motor" joint="panda_joint1" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="panda_joint2_motor" joint="panda_joint2" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="panda_joint3_motor" joint="panda_joint3" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="panda_joint4_motor" joint="panda_joint4" ctrllimited="true" ctrlrange="-87 87"/>
    <motor name="panda_joint5_motor" joint="panda_joint5" ctrllimited="true" ctrlrange="-12 12"/>
    <motor name="panda_joint6_motor" joint="panda_joint6" ctrllimited="true" ctrlrange="-12 12"/>
    <motor name="panda_joint7_motor" joint="panda_joint7" ctrllimited="true" ctrlrange="-12 12"/>
  </actuator>
</mujoco>
