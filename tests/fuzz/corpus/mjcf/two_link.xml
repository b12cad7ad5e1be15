<!-- The paper's planar two-link arm (Valency & Zacksenhouse 2003, Sec. 5.1) as an MJCF for
     MuJoCo 2.2.2; the same arm, numbers and choices as models/two_link.urdf (see there). The
     site "tip" is the URDF's tip link. The geoms are for looking only: no mass (the inertials
     are explicit), no contacts. -->
<mujoco model="two_link">
  <compiler angle="radian" inertiafromgeom="false"/>
  <default>
    <geom type="capsule" size="0.02" contype="0" conaffinity="0" rgba="0.7 0.7 0.8 1"/>
  </default>
  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="joint1" type="hinge" axis="0 0 1"/>
      <inertial pos="0.2 0 0" mass="8" diaginertia="0.10666666666666669 0.10666666666666669 0.10666666666666669"/>
      <geom fromto="0 0 0 0.4 0 0"/>
      <body name="link2" pos="0.4 0 0">
        <joint name="joint2" type="hinge" axis="0 0 1"/>
        <inertial pos="0.21666666666666667 0 0" mass="9" diaginertia="0.0875 0.0875 0.0875"/>
        <geom fromto="0 0 0 0.3 0 0"/>
        <site name="tip" pos="0.3 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
