<?xml version="1.0"?>
<!-- The paper's planar two-link arm (Valency & Zacksenhouse 2003, Sec. 5.1) as a URDF; the same
     arm as models/two_link.xml and as impctl's closed forms (impctl/robot/planar_two_link.hpp).
     Source of every number: the paper's l1 = 0.4 m, l2 = 0.3 m, m1 = 8 kg, m2 = 5 kg, end load
     4 kg; impctl's choices for what it leaves open (docs/reproduction.md): uniform slender links
     (centre of mass mid-link, I = m l^2 / 12) and the load a point mass at the tip, merged into
     link2 (mass 9 kg, centre of mass (5 * 0.15 + 4 * 0.3) / 9 m, inertia about it 0.0875 kg m^2).
     The joints turn about z, so gravity along -z exerts no joint torque (the paper's horizontal
     arm). The x and y moments equal z's: they never act (the arm turns about z only), and equal
     moments satisfy MuJoCo's triangle inequality. Tip link: tip. -->
<robot name="two_link">
  <link name="base"/>
  <joint name="joint1" type="continuous">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="8"/>
      <inertia ixx="0.10666666666666669" ixy="0" ixz="0" iyy="0.10666666666666669" iyz="0" izz="0.10666666666666669"/>
    </inertial>
  </link>
  <joint name="joint2" type="continuous">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.21666666666666667 0 0" rpy="0 0 0"/>
      <mass value="nan"/>
      <inertia ixx="0.0875" ixy="0" ixz="0" iyy="0.0875" iyz="0" izz="0.0875"/>
    </inertial>
  </link>
  <joint name="tip_joint" type="fixed">
    <parent link="link2"/>
    <child link="tip"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
