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
    <body name="link