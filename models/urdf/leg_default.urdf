<?xml version="1.0" encoding="utf-8"?>
<!-- leg model of subject 'default' (height 1.75 m, mass 75.0 kg, male), anthropometric table deLeva1996. Generated; do not edit. Regenerate with: humanbody regenerate -->
<robot name="leg_default">
  <mujoco>
    <compiler fusestatic="false" discardvisual="false" />
  </mujoco>
  <humanbody kind="leg" effector="effector" side="right">
    <provenance key="generator" value="humanbody 0.1.0" />
    <provenance key="chain" value="leg" />
    <provenance key="subject" value="default" />
    <provenance key="height_m" value="1.75" />
    <provenance key="mass_kg" value="75.0" />
    <provenance key="sex" value="male" />
    <provenance key="measured_lengths_m" value="none" />
    <provenance key="table" value="deLeva1996" />
    <provenance key="table_grade" value="A" />
    <provenance key="table_citation" value="de Leva P. (1996). Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters. Journal of Biomechanics 29(9): 1223-1230." />
    <provenance key="variant" value="gait" />
    <length name="femur" value="0.4243825387708213" />
    <length name="tibia" value="0.4362435381964388" />
    <length name="foot" value="0.25943423319931075" />
    <thesis_offset joint="knee_flexion_r" rad="0.0" sign="-1.0" />
    <thesis_offset joint="ankle_dorsiflexion_r" rad="1.5707963267948966" />
  </humanbody>
  <link name="root" />
  <link name="thesis_0" />
  <link name="hip_flexion_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="hip_adduction_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="thigh">
    <inertial>
      <origin xyz="0.17378464962665133 0.0 0.0" rpy="0 0 0" />
      <mass value="10.620000000000001" />
      <inertia ixx="0.04246313619487401" ixy="0.0" ixz="0.0" iyy="0.2070290673784676" iyz="0.0" izz="0.2070290673784676" />
    </inertial>
    <visual name="thigh_visual_0">
      <origin xyz="0.21219126938541066 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.08942496375263918" length="0.4243825387708213" />
      </geometry>
      <material name="thigh_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="thigh_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.05365497825158351" />
      </geometry>
      <material name="thigh_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="shank">
    <inertial>
      <origin xyz="0.19452099368179207 0.0 0.0" rpy="0 0 0" />
      <mass value="3.2475" />
      <inertia ixx="0.006556644294323336" ixy="0.0" ixz="0.0" iyy="0.04018718024680695" iyz="0.0" izz="0.03831826778134991" />
    </inertial>
    <visual name="shank_visual_0">
      <origin xyz="0.2181217690982194 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.06354497740614799" length="0.4362435381964388" />
      </geometry>
      <material name="shank_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="shank_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.038126986443688796" />
      </geometry>
      <material name="shank_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="ankle_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="foot">
    <inertial>
      <origin xyz="0.1145402139574957 0.0 0.0" rpy="0 0 0" />
      <mass value="1.0275" />
      <inertia ixx="0.0010633586423195141" ixy="0.0" ixz="0.0" iyy="0.004567753314682727" iyz="0.0" izz="0.004151151307572115" />
    </inertial>
    <visual name="foot_visual_0">
      <origin xyz="0.06485855829982769 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.12971711659965537 0.04549503098065687 0.09099006196131373" />
      </geometry>
      <material name="foot_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="foot_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.022747515490328434" />
      </geometry>
      <material name="foot_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="toes">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
    <visual name="toes_visual_0">
      <origin xyz="0.06485855829982769 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.12971711659965537 0.022747515490328434 0.09099006196131373" />
      </geometry>
      <material name="toes_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="toes_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.011373757745164217" />
      </geometry>
      <material name="toes_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="effector" />
  <link name="hip" />
  <link name="knee" />
  <link name="ankle" />
  <link name="toe" />
  <link name="thigh_com" />
  <link name="shank_com" />
  <link name="foot_com" />
  <joint name="thesis_0_fixed" type="fixed">
    <parent link="root" />
    <child link="thesis_0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
  </joint>
  <joint name="hip_flexion_r" type="revolute">
    <parent link="thesis_0" />
    <child link="hip_flexion_link" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.5235987755982988" upper="2.0943951023931953" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="hip_adduction_r" type="revolute">
    <parent link="hip_flexion_link" />
    <child link="hip_adduction_link" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-0.7853981633974483" upper="0.5235987755982988" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="hip_rotation_r" type="revolute">
    <parent link="hip_adduction_link" />
    <child link="thigh" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="-1.0 0.0 0.0" />
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="knee_flexion_r" type="revolute">
    <parent link="thigh" />
    <child link="shank" />
    <origin xyz="0.4243825387708213 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit lower="-0.17453292519943295" upper="2.356194490192345" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="ankle_inversion_r" type="revolute">
    <parent link="shank" />
    <child link="ankle_link" />
    <origin xyz="0.4362435381964388 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.2617993877991494" upper="0.6108652381980153" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="ankle_dorsiflexion_r" type="revolute">
    <parent link="ankle_link" />
    <child link="foot" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -1.5707963267948966 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.8726646259971648" upper="0.8726646259971648" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="toe_extension_r" type="revolute">
    <parent link="foot" />
    <child link="toes" />
    <origin xyz="0.12971711659965537 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.6981317007977318" upper="1.2217304763960306" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="effector_fixed" type="fixed">
    <parent link="toes" />
    <child link="effector" />
    <origin xyz="0.12971711659965537 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="hip_fixed" type="fixed">
    <parent link="thigh" />
    <child link="hip" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="knee_fixed" type="fixed">
    <parent link="shank" />
    <child link="knee" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ankle_fixed" type="fixed">
    <parent link="foot" />
    <child link="ankle" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="toe_fixed" type="fixed">
    <parent link="toes" />
    <child link="toe" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="thigh_com_fixed" type="fixed">
    <parent link="thigh" />
    <child link="thigh_com" />
    <origin xyz="0.17378464962665133 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="shank_com_fixed" type="fixed">
    <parent link="shank" />
    <child link="shank_com" />
    <origin xyz="0.19452099368179207 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="foot_com_fixed" type="fixed">
    <parent link="foot" />
    <child link="foot_com" />
    <origin xyz="0.1145402139574957 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
