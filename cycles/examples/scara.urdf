<?xml version="1.0"?>
<!-- A two-axis horizontal SCARA arm, the example robot of docs/formats.md.
     Both joints turn about the vertical z axis, so gravity loads neither joint: the torques are
     inertia, Coriolis, and the joint friction of <dynamics> (damping in N*m*s/rad, Coulomb
     friction in N*m, both at the joint). Figures are plausible for a 0.55 m reach arm, not a
     product's datasheet: upper arm 0.325 m, 3.5 kg with the elbow motor and reducer near its
     far end; forearm 0.225 m, 1.8 kg; a tool flange frame tool0 at the forearm's end for a
     payload (kaplane cycle urdf ... payload-frame tool0). -->
<robot name="scara_two_axis">
  <link name="base"/>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.2 0 0" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.035" iyz="0" izz="0.035"/>
    </inertial>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
  </link>
  <link name="tool0"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="60" velocity="6"/>
    <dynamics damping="0.5" friction="1.5"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.325 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="25" velocity="8"/>
    <dynamics damping="0.2" friction="0.8"/>
  </joint>
  <joint name="flange" type="fixed">
    <parent link="forearm"/>
    <child link="tool0"/>
    <origin xyz="0.225 0 0" rpy="0 0 0"/>
  </joint>
</robot>
