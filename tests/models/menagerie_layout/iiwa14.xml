<!-- A robot file in MuJoCo Menagerie's layout, written for impctl's tests: the KUKA LBR iiwa 14
     of models/iiwa14.xml (the same kinematics and inertials, so that the two read as the same
     robot), laid out as Menagerie lays out its arms: default classes (visual and collision geoms,
     each joint's range and actuator), mesh assets under meshdir="assets" that are NOT shipped (the
     visual geoms use them; every body's inertial is explicit), collision primitives, a base body
     welded to the world with a mass of its own, position servos (general, affine bias) with force
     ranges, a light and a camera, an integrator MuJoCo 2.2.2 does not know, and a "home" keyframe
     with its controls. -->
<mujoco model="iiwa14 (Menagerie layout)">
  <compiler angle="radian" meshdir="assets" autolimits="true"/>
  <option integrator="implicitfast"/>
  <default>
    <default class="iiwa">
      <material specular="0.5" shininess="0.25"/>
      <joint axis="0 0 1"/>
      <general gaintype="fixed" biastype="affine" gainprm="2000" biasprm="0 -2000 -200"/>
      <default class="joint1">
        <joint range="-2.9670597283903604 2.9670597283903604"/>
        <general ctrlrange="-2.9670597283903604 2.9670597283903604" forcerange="-320 320"/>
      </default>
      <default class="joint2">
        <joint range="-2.0943951023931953 2.0943951023931953"/>
        <general ctrlrange="-2.0943951023931953 2.0943951023931953" forcerange="-320 320"/>
      </default>
      <default class="joint3">
        <joint range="-2.9670597283903604 2.9670597283903604"/>
        <general ctrlrange="-2.9670597283903604 2.9670597283903604" forcerange="-176 176"/>
      </default>
      <default class="joint4">
        <joint range="-2.0943951023931953 2.0943951023931953"/>
        <general ctrlrange="-2.0943951023931953 2.0943951023931953" forcerange="-176 176"/>
      </default>
      <default class="joint5">
        <joint range="-2.9670597283903604 2.9670597283903604"/>
        <general ctrlrange="-2.9670597283903604 2.9670597283903604" forcerange="-110 110"/>
      </default>
      <default class="joint6">
        <joint range="-2.0943951023931953 2.0943951023931953"/>
        <general ctrlrange="-2.0943951023931953 2.0943951023931953" forcerange="-40 40"/>
      </default>
      <default class="joint7">
        <joint range="-3.0543261909900767 3.0543261909900767"/>
        <general ctrlrange="-3.0543261909900767 3.0543261909900767" forcerange="-40 40"/>
      </default>
      <default class="visual">
        <geom type="mesh" contype="0" conaffinity="0" group="2"/>
      </default>
      <default class="collision">
        <geom group="3" type="capsule" size="0.06"/>
      </default>
    </default>
  </default>
  <asset>
    <material class="iiwa" name="gray" rgba="0.4 0.4 0.4 1"/>
    <material class="iiwa" name="orange" rgba="1 0.42 0.04 1"/>
    <mesh file="link_0.obj"/>
    <mesh file="link_1.obj"/>
    <mesh file="link_2.obj"/>
    <mesh file="link_3.obj"/>
    <mesh file="link_4.obj"/>
    <mesh file="link_5.obj"/>
    <mesh file="link_6.obj"/>
    <mesh file="link_7.obj"/>
  </asset>
  <worldbody>
    <light name="top" pos="0 0 2" mode="trackcom"/>
    <camera name="front" pos="2 0 1" xyaxes="0 1 0 -0.4 0 1"/>
    <body name="base" childclass="iiwa">
      <inertial mass="5" pos="-0.1 0 0.07" diaginertia="0.05 0.06 0.03"/>
      <geom mesh="link_0" material="gray" class="visual"/>
      <geom class="collision" type="cylinder" size="0.12 0.07" pos="0 0 0.07"/>
      <body name="link1" pos="0 0 0.1575">
        <inertial pos="0 -0.03 0.12" mass="5.76" diaginertia="0.033 0.0333 0.0123"/>
        <joint name="joint1" class="joint1"/>
        <geom mesh="link_1" material="gray" class="visual"/>
        <geom class="collision" fromto="0 0 0 0 0 0.2025"/>
        <body name="link2" pos="0 0 0.2025" quat="0 0 0.7071067811865475 0.7071067811865476">
          <inertial pos="0.0003 0.059 0.042" mass="6.35" diaginertia="0.0305 0.0304 0.011"/>
          <joint name="joint2" class="joint2"/>
          <geom mesh="link_2" material="orange" class="visual"/>
          <geom class="collision" fromto="0 0 0 0 0.2045 0"/>
          <body name="link3" pos="0 0.2045 0" quat="0 0 0.7071067811865475 0.7071067811865476">
            <inertial pos="0 0.03 0.13" mass="3.5" diaginertia="0.025 0.0238 0.0076"/>
            <joint name="joint3" class="joint3"/>
            <geom mesh="link_3" material="gray" class="visual"/>
            <geom class="collision" fromto="0 0 0 0 0 0.2155"/>
            <body name="link4" pos="0 0 0.2155" quat="0.7071067811865476 0.7071067811865475 0 0">
              <inertial pos="0 0.067 0.034" mass="3.5" diaginertia="0.017 0.0164 0.006"/>
              <joint name="joint4" class="joint4"/>
              <geom mesh="link_4" material="orange" class="visual"/>
              <geom class="collision" fromto="0 0 0 0 0.1845 0"/>
              <body name="link5" pos="0 0.1845 0" quat="0 0 0.7071067811865476 0.7071067811865475">
                <inertial pos="0.0001 0.021 0.076" mass="3.5" diaginertia="0.01 0.0087 0.00449"/>
                <joint name="joint5" class="joint5"/>
                <geom mesh="link_5" material="gray" class="visual"/>
                <geom class="collision" fromto="0 0 0 0 0 0.2155"/>
                <body name="link6" pos="0 0 0.2155" quat="0.7071067811865476 0.7071067811865475 0 0">
                  <inertial pos="0 0.0006 0.0004" mass="1.8" diaginertia="0.0049 0.0047 0.0036"/>
                  <joint name="joint6" class="joint6"/>
                  <geom mesh="link_6" material="orange" class="visual"/>
                  <geom class="collision" fromto="0 0 0 0 0.081 0"/>
                  <body name="link7" pos="0 0.081 0" quat="0 0 0.7071067811865476 0.7071067811865475">
                    <inertial pos="0 0 0.02" mass="1.2" diaginertia="0.001 0.001 0.001"/>
                    <joint name="joint7" class="joint7"/>
                    <geom mesh="link_7" material="gray" class="visual"/>
                    <geom class="collision" fromto="0 0 0 0 0 0.045"/>
                    <site name="attachment_site" pos="0 0 0.045"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general class="joint1" name="actuator1" joint="joint1"/>
    <general class="joint2" name="actuator2" joint="joint2"/>
    <general class="joint3" name="actuator3" joint="joint3"/>
    <general class="joint4" name="actuator4" joint="joint4"/>
    <general class="joint5" name="actuator5" joint="joint5"/>
    <general class="joint6" name="actuator6" joint="joint6"/>
    <general class="joint7" name="actuator7" joint="joint7"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 0.785398 0 -1.5708 0 0.785398 0" ctrl="0 0.785398 0 -1.5708 0 0.785398 0"/>
  </keyframe>
</mujoco>
