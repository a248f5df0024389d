<?xml version="1.0" encoding="utf-8"?>
<!-- body model of subject 'default' (height 1.75 m, mass 75.0 kg, male), anthropometric table deLeva1996. Generated; do not edit. Regenerate with: humanbody regenerate -->
<robot name="body_default">
  <mujoco>
    <compiler fusestatic="false" discardvisual="false" />
  </mujoco>
  <humanbody kind="body" effector="effector">
    <provenance key="generator" value="humanbody 0.1.0" />
    <provenance key="chain" value="body" />
    <provenance key="subject" value="default" />
    <provenance key="height_m" value="1.75" />
    <provenance key="mass_kg" value="75.0" />
    <provenance key="sex" value="male" />
    <provenance key="measured_lengths_m" value="none" />
    <provenance key="table" value="deLeva1996" />
    <provenance key="table_grade" value="A" />
    <provenance key="table_citation" value="de Leva P. (1996). Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters. Journal of Biomechanics 29(9): 1223-1230." />
    <provenance key="variant" value="gait" />
    <length name="trunk" value="0.5346496266513497" />
    <length name="neck" value="0.091" />
    <length name="head" value="0.2275" />
    <length name="humerus" value="0.28315623205054563" />
    <length name="ulna" value="0.2702900631820792" />
    <length name="hand" value="0.189" />
    <length name="femur" value="0.4243825387708213" />
    <length name="tibia" value="0.4362435381964388" />
    <length name="foot" value="0.25943423319931075" />
    <spring name="k1" link="trunk" height="0.29480580413555424" stiffness="0.0" count="2" />
    <spring name="k2" link="neck" height="0.0455" stiffness="0.0" count="2" />
    <spring name="k3" link="head" height="0.11375" stiffness="0.0" count="2" />
    <thesis_offset joint="knee_flexion_r" rad="0.0" sign="-1.0" />
    <thesis_offset joint="ankle_dorsiflexion_r" rad="1.5707963267948966" />
    <thesis_offset joint="knee_flexion_l" rad="0.0" sign="-1.0" />
    <thesis_offset joint="ankle_dorsiflexion_l" rad="1.5707963267948966" />
  </humanbody>
  <link name="root" />
  <link name="thesis_0" />
  <link name="lumbar_extension_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="lumbar_bending_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="trunk">
    <inertial>
      <origin xyz="0.0 0.0 0.29480580413555424" rpy="0 0 0" />
      <mass value="32.59484" />
      <inertia ixx="1.2893572572980205" ixy="0.0" ixz="0.0" iyy="1.1218798271042703" iyz="0.0" izz="0.339902316044406" />
    </inertial>
    <visual name="trunk_visual_0">
      <origin xyz="0.0 0.0 0.26732481332567487" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.14441677184745766" length="0.5346496266513497" />
      </geometry>
      <material name="trunk_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="trunk_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.043325031554237295" />
      </geometry>
      <material name="trunk_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="neck">
    <inertial>
      <origin xyz="0.0 0.0 0.0455" rpy="0 0 0" />
      <mass value="1.3184265000000002" />
      <inertia ixx="0.00181830241403125" ixy="0.0" ixz="0.0" iyy="0.00181830241403125" iyz="0.0" izz="0.0018169565203125003" />
    </inertial>
    <visual name="neck_visual_0">
      <origin xyz="0.0 0.0 0.0455" rpy="0.0 0.0 0.0" />
      <geometry>
        <cylinder radius="0.0525" length="0.091" />
      </geometry>
      <material name="neck_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="neck_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.042" />
      </geometry>
      <material name="neck_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="head">
    <inertial>
      <origin xyz="0.0 0.0 0.11375" rpy="0 0 0" />
      <mass value="3.8865734999999995" />
      <inertia ixx="0.020115446970937496" ixy="0.0" ixz="0.0" iyy="0.020115446970937496" iyz="0.0" izz="0.020115446970937496" />
    </inertial>
    <visual name="head_visual_0">
      <origin xyz="0.0 0.0 0.11375" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.11375" />
      </geometry>
      <material name="head_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
  </link>
  <link name="effector" />
  <link name="lumbosacral" />
  <link name="cervicale" />
  <link name="atlanto_occipital" />
  <link name="trunk_com" />
  <link name="neck_com" />
  <link name="head_com" />
  <link name="thesis_0_arm_r" />
  <link name="shoulder_link_r">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="humerus_r">
    <inertial>
      <origin xyz="0.16343777713957494 0.0 0.0" rpy="0 0 0" />
      <mass value="2.0324999999999998" />
      <inertia ixx="0.004068150182854756" ixy="0.0" ixz="0.0" iyy="0.011791997091073269" iyz="0.0" izz="0.01323648047598051" />
    </inertial>
    <visual name="humerus_r_visual_0">
      <origin xyz="0.14157811602527282 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.06327005461454249" length="0.28315623205054563" />
      </geometry>
      <material name="humerus_r_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="humerus_r_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.03796203276872549" />
      </geometry>
      <material name="humerus_r_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="forearm_r">
    <inertial>
      <origin xyz="0.12363067489948303 0.0 0.0" rpy="0 0 0" />
      <mass value="1.2149999999999999" />
      <inertia ixx="0.0012995924455448263" ixy="0.0" ixz="0.0" iyy="0.006761679812295794" iyz="0.0" izz="0.006233445767938354" />
    </inertial>
    <visual name="forearm_r_visual_0">
      <origin xyz="0.1351450315910396 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.04625199264834005" length="0.2702900631820792" />
      </geometry>
      <material name="forearm_r_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="forearm_r_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.02775119558900403" />
      </geometry>
      <material name="forearm_r_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="wrist_link_r">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="hand_r">
    <inertial>
      <origin xyz="0.06845002871912692 0.0 0.0" rpy="0 0 0" />
      <mass value="0.4575" />
      <inertia ixx="0.0005522973131295546" ixy="0.0" ixz="0.0" iyy="0.0013545762995334993" iyz="0.0" izz="0.000903896938445605" />
    </inertial>
    <visual name="hand_r_visual_0">
      <origin xyz="0.04725 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.0945 0.0245683459131179 0.0982733836524716" />
      </geometry>
      <material name="hand_r_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="hand_r_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.01228417295655895" />
      </geometry>
      <material name="hand_r_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="fingers_r">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
    <visual name="fingers_r_visual_0">
      <origin xyz="0.04725 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.0945 0.0245683459131179 0.07861870692197728" />
      </geometry>
      <material name="fingers_r_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="fingers_r_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.01228417295655895" />
      </geometry>
      <material name="fingers_r_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="arm_effector_r" />
  <link name="shoulder_r" />
  <link name="elbow_r" />
  <link name="wrist_r" />
  <link name="finger_r" />
  <link name="humerus_com_r" />
  <link name="forearm_com_r" />
  <link name="hand_com_r" />
  <link name="thesis_0_leg_r" />
  <link name="hip_flexion_link_r">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="hip_adduction_link_r">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="thigh_r">
    <inertial>
      <origin xyz="0.17378464962665133 0.0 0.0" rpy="0 0 0" />
      <mass value="10.620000000000001" />
      <inertia ixx="0.04246313619487401" ixy="0.0" ixz="0.0" iyy="0.2070290673784676" iyz="0.0" izz="0.2070290673784676" />
    </inertial>
    <visual name="thigh_r_visual_0">
      <origin xyz="0.21219126938541066 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.08942496375263918" length="0.4243825387708213" />
      </geometry>
      <material name="thigh_r_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="thigh_r_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.05365497825158351" />
      </geometry>
      <material name="thigh_r_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="shank_r">
    <inertial>
      <origin xyz="0.19452099368179207 0.0 0.0" rpy="0 0 0" />
      <mass value="3.2475" />
      <inertia ixx="0.006556644294323336" ixy="0.0" ixz="0.0" iyy="0.04018718024680695" iyz="0.0" izz="0.03831826778134991" />
    </inertial>
    <visual name="shank_r_visual_0">
      <origin xyz="0.2181217690982194 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.06354497740614799" length="0.4362435381964388" />
      </geometry>
      <material name="shank_r_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="shank_r_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.038126986443688796" />
      </geometry>
      <material name="shank_r_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="ankle_link_r">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="foot_r">
    <inertial>
      <origin xyz="0.1145402139574957 0.0 0.0" rpy="0 0 0" />
      <mass value="1.0275" />
      <inertia ixx="0.0010633586423195141" ixy="0.0" ixz="0.0" iyy="0.004567753314682727" iyz="0.0" izz="0.004151151307572115" />
    </inertial>
    <visual name="foot_r_visual_0">
      <origin xyz="0.06485855829982769 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.12971711659965537 0.04549503098065687 0.09099006196131373" />
      </geometry>
      <material name="foot_r_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="foot_r_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.022747515490328434" />
      </geometry>
      <material name="foot_r_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="toes_r">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
    <visual name="toes_r_visual_0">
      <origin xyz="0.06485855829982769 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.12971711659965537 0.022747515490328434 0.09099006196131373" />
      </geometry>
      <material name="toes_r_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="toes_r_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.011373757745164217" />
      </geometry>
      <material name="toes_r_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="leg_effector_r" />
  <link name="hip_r" />
  <link name="knee_r" />
  <link name="ankle_r" />
  <link name="toe_r" />
  <link name="thigh_com_r" />
  <link name="shank_com_r" />
  <link name="foot_com_r" />
  <link name="thesis_0_arm_l" />
  <link name="shoulder_link_l">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="humerus_l">
    <inertial>
      <origin xyz="0.16343777713957494 0.0 0.0" rpy="0 0 0" />
      <mass value="2.0324999999999998" />
      <inertia ixx="0.004068150182854756" ixy="0.0" ixz="0.0" iyy="0.011791997091073269" iyz="0.0" izz="0.01323648047598051" />
    </inertial>
    <visual name="humerus_l_visual_0">
      <origin xyz="0.14157811602527282 0.0 0.0" rpy="0.0 -1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.06327005461454249" length="0.28315623205054563" />
      </geometry>
      <material name="humerus_l_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="humerus_l_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.03796203276872549" />
      </geometry>
      <material name="humerus_l_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="forearm_l">
    <inertial>
      <origin xyz="0.12363067489948303 0.0 0.0" rpy="0 0 0" />
      <mass value="1.2149999999999999" />
      <inertia ixx="0.0012995924455448263" ixy="0.0" ixz="0.0" iyy="0.006761679812295794" iyz="0.0" izz="0.006233445767938354" />
    </inertial>
    <visual name="forearm_l_visual_0">
      <origin xyz="0.1351450315910396 0.0 0.0" rpy="0.0 -1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.04625199264834005" length="0.2702900631820792" />
      </geometry>
      <material name="forearm_l_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="forearm_l_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.02775119558900403" />
      </geometry>
      <material name="forearm_l_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="wrist_link_l">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="hand_l">
    <inertial>
      <origin xyz="0.06845002871912692 0.0 0.0" rpy="0 0 0" />
      <mass value="0.4575" />
      <inertia ixx="0.0005522973131295546" ixy="0.0" ixz="0.0" iyy="0.0013545762995334993" iyz="0.0" izz="0.000903896938445605" />
    </inertial>
    <visual name="hand_l_visual_0">
      <origin xyz="0.04725 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.0945 0.0245683459131179 0.0982733836524716" />
      </geometry>
      <material name="hand_l_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="hand_l_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.01228417295655895" />
      </geometry>
      <material name="hand_l_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="fingers_l">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
    <visual name="fingers_l_visual_0">
      <origin xyz="0.04725 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.0945 0.0245683459131179 0.07861870692197728" />
      </geometry>
      <material name="fingers_l_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="fingers_l_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.01228417295655895" />
      </geometry>
      <material name="fingers_l_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="arm_effector_l" />
  <link name="shoulder_l" />
  <link name="elbow_l" />
  <link name="wrist_l" />
  <link name="finger_l" />
  <link name="humerus_com_l" />
  <link name="forearm_com_l" />
  <link name="hand_com_l" />
  <link name="thesis_0_leg_l" />
  <link name="hip_flexion_link_l">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="hip_adduction_link_l">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="thigh_l">
    <inertial>
      <origin xyz="0.17378464962665133 0.0 0.0" rpy="0 0 0" />
      <mass value="10.620000000000001" />
      <inertia ixx="0.04246313619487401" ixy="0.0" ixz="0.0" iyy="0.2070290673784676" iyz="0.0" izz="0.2070290673784676" />
    </inertial>
    <visual name="thigh_l_visual_0">
      <origin xyz="0.21219126938541066 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.08942496375263918" length="0.4243825387708213" />
      </geometry>
      <material name="thigh_l_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="thigh_l_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.05365497825158351" />
      </geometry>
      <material name="thigh_l_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="shank_l">
    <inertial>
      <origin xyz="0.19452099368179207 0.0 0.0" rpy="0 0 0" />
      <mass value="3.2475" />
      <inertia ixx="0.006556644294323336" ixy="0.0" ixz="0.0" iyy="0.04018718024680695" iyz="0.0" izz="0.03831826778134991" />
    </inertial>
    <visual name="shank_l_visual_0">
      <origin xyz="0.2181217690982194 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.06354497740614799" length="0.4362435381964388" />
      </geometry>
      <material name="shank_l_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="shank_l_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.038126986443688796" />
      </geometry>
      <material name="shank_l_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="ankle_link_l">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="foot_l">
    <inertial>
      <origin xyz="0.1145402139574957 0.0 0.0" rpy="0 0 0" />
      <mass value="1.0275" />
      <inertia ixx="0.0010633586423195141" ixy="0.0" ixz="0.0" iyy="0.004567753314682727" iyz="0.0" izz="0.004151151307572115" />
    </inertial>
    <visual name="foot_l_visual_0">
      <origin xyz="0.06485855829982769 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.12971711659965537 0.04549503098065687 0.09099006196131373" />
      </geometry>
      <material name="foot_l_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="foot_l_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.022747515490328434" />
      </geometry>
      <material name="foot_l_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="toes_l">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
    <visual name="toes_l_visual_0">
      <origin xyz="0.06485855829982769 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <box size="0.12971711659965537 0.022747515490328434 0.09099006196131373" />
      </geometry>
      <material name="toes_l_material_0">
        <color rgba="0.93 0.76 0.64 1.0" />
      </material>
    </visual>
    <visual name="toes_l_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.011373757745164217" />
      </geometry>
      <material name="toes_l_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="leg_effector_l" />
  <link name="hip_l" />
  <link name="knee_l" />
  <link name="ankle_l" />
  <link name="toe_l" />
  <link name="thigh_com_l" />
  <link name="shank_com_l" />
  <link name="foot_com_l" />
  <link name="pelvis" />
  <link name="floor" />
  <joint name="thesis_0_fixed" type="fixed">
    <parent link="root" />
    <child link="thesis_0" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="lumbar_extension" type="revolute">
    <parent link="thesis_0" />
    <child link="lumbar_extension_link" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 -1.0 0.0" />
    <limit lower="-1.3962634015954636" upper="0.4363323129985824" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="lumbar_bending" type="revolute">
    <parent link="lumbar_extension_link" />
    <child link="lumbar_bending_link" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-0.6108652381980153" upper="0.6108652381980153" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="lumbar_rotation" type="revolute">
    <parent link="lumbar_bending_link" />
    <child link="trunk" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.7853981633974483" upper="0.7853981633974483" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="neck_flexion" type="revolute">
    <parent link="trunk" />
    <child link="neck" />
    <origin xyz="0.0 0.0 0.5346496266513497" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-0.9599310885968813" upper="1.5707963267948966" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="head_flexion" type="revolute">
    <parent link="neck" />
    <child link="head" />
    <origin xyz="0.0 0.0 0.091" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-0.9599310885968813" upper="1.5707963267948966" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="effector_fixed" type="fixed">
    <parent link="head" />
    <child link="effector" />
    <origin xyz="0.0 0.0 0.2275" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="lumbosacral_fixed" type="fixed">
    <parent link="trunk" />
    <child link="lumbosacral" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="cervicale_fixed" type="fixed">
    <parent link="neck" />
    <child link="cervicale" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="atlanto_occipital_fixed" type="fixed">
    <parent link="head" />
    <child link="atlanto_occipital" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="trunk_com_fixed" type="fixed">
    <parent link="trunk" />
    <child link="trunk_com" />
    <origin xyz="0.0 0.0 0.29480580413555424" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="neck_com_fixed" type="fixed">
    <parent link="neck" />
    <child link="neck_com" />
    <origin xyz="0.0 0.0 0.0455" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="head_com_fixed" type="fixed">
    <parent link="head" />
    <child link="head_com" />
    <origin xyz="0.0 0.0 0.11375" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="thesis_0_arm_r_fixed" type="fixed">
    <parent link="trunk" />
    <child link="thesis_0_arm_r" />
    <origin xyz="0.0 -0.18025 0.5346496266513497" rpy="1.5707963267948966 1.5707963267948966 0.0" />
  </joint>
  <joint name="shoulder_flexion_r" type="revolute">
    <parent link="thesis_0_arm_r" />
    <child link="shoulder_link_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.0471975511965976" upper="3.141592653589793" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="shoulder_abduction_r" type="revolute">
    <parent link="shoulder_link_r" />
    <child link="humerus_r" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.7853981633974483" upper="3.141592653589793" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="elbow_flexion_r" type="revolute">
    <parent link="humerus_r" />
    <child link="forearm_r" />
    <origin xyz="0.28315623205054563 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="0.0" upper="2.6179938779914944" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="wrist_deviation_r" type="revolute">
    <parent link="forearm_r" />
    <child link="wrist_link_r" />
    <origin xyz="0.2702900631820792 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.3490658503988659" upper="0.5235987755982988" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="wrist_flexion_r" type="revolute">
    <parent link="wrist_link_r" />
    <child link="hand_r" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="finger_flexion_r" type="revolute">
    <parent link="hand_r" />
    <child link="fingers_r" />
    <origin xyz="0.0945 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.7853981633974483" upper="1.5707963267948966" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="arm_effector_r_fixed" type="fixed">
    <parent link="fingers_r" />
    <child link="arm_effector_r" />
    <origin xyz="0.0945 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="shoulder_r_fixed" type="fixed">
    <parent link="humerus_r" />
    <child link="shoulder_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="elbow_r_fixed" type="fixed">
    <parent link="forearm_r" />
    <child link="elbow_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="wrist_r_fixed" type="fixed">
    <parent link="hand_r" />
    <child link="wrist_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="finger_r_fixed" type="fixed">
    <parent link="fingers_r" />
    <child link="finger_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="humerus_com_r_fixed" type="fixed">
    <parent link="humerus_r" />
    <child link="humerus_com_r" />
    <origin xyz="0.16343777713957494 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="forearm_com_r_fixed" type="fixed">
    <parent link="forearm_r" />
    <child link="forearm_com_r" />
    <origin xyz="0.12363067489948303 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="hand_com_r_fixed" type="fixed">
    <parent link="hand_r" />
    <child link="hand_com_r" />
    <origin xyz="0.06845002871912692 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="thesis_0_leg_r_fixed" type="fixed">
    <parent link="root" />
    <child link="thesis_0_leg_r" />
    <origin xyz="0.0 -0.09197999999999999 0.0" rpy="0.0 1.5707963267948966 0.0" />
  </joint>
  <joint name="hip_flexion_r" type="revolute">
    <parent link="thesis_0_leg_r" />
    <child link="hip_flexion_link_r" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.5235987755982988" upper="2.0943951023931953" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="hip_adduction_r" type="revolute">
    <parent link="hip_flexion_link_r" />
    <child link="hip_adduction_link_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-0.7853981633974483" upper="0.5235987755982988" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="hip_rotation_r" type="revolute">
    <parent link="hip_adduction_link_r" />
    <child link="thigh_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="-1.0 0.0 0.0" />
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="knee_flexion_r" type="revolute">
    <parent link="thigh_r" />
    <child link="shank_r" />
    <origin xyz="0.4243825387708213 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit lower="-0.17453292519943295" upper="2.356194490192345" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="ankle_inversion_r" type="revolute">
    <parent link="shank_r" />
    <child link="ankle_link_r" />
    <origin xyz="0.4362435381964388 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.2617993877991494" upper="0.6108652381980153" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="ankle_dorsiflexion_r" type="revolute">
    <parent link="ankle_link_r" />
    <child link="foot_r" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 -1.5707963267948966 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.8726646259971648" upper="0.8726646259971648" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="toe_extension_r" type="revolute">
    <parent link="foot_r" />
    <child link="toes_r" />
    <origin xyz="0.12971711659965537 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.6981317007977318" upper="1.2217304763960306" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="leg_effector_r_fixed" type="fixed">
    <parent link="toes_r" />
    <child link="leg_effector_r" />
    <origin xyz="0.12971711659965537 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="hip_r_fixed" type="fixed">
    <parent link="thigh_r" />
    <child link="hip_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="knee_r_fixed" type="fixed">
    <parent link="shank_r" />
    <child link="knee_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ankle_r_fixed" type="fixed">
    <parent link="foot_r" />
    <child link="ankle_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="toe_r_fixed" type="fixed">
    <parent link="toes_r" />
    <child link="toe_r" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="thigh_com_r_fixed" type="fixed">
    <parent link="thigh_r" />
    <child link="thigh_com_r" />
    <origin xyz="0.17378464962665133 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="shank_com_r_fixed" type="fixed">
    <parent link="shank_r" />
    <child link="shank_com_r" />
    <origin xyz="0.19452099368179207 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="foot_com_r_fixed" type="fixed">
    <parent link="foot_r" />
    <child link="foot_com_r" />
    <origin xyz="0.1145402139574957 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="thesis_0_arm_l_fixed" type="fixed">
    <parent link="trunk" />
    <child link="thesis_0_arm_l" />
    <origin xyz="0.0 0.18025 0.5346496266513497" rpy="1.5707963267948966 1.5707963267948966 0.0" />
  </joint>
  <joint name="shoulder_flexion_l" type="revolute">
    <parent link="thesis_0_arm_l" />
    <child link="shoulder_link_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.0471975511965976" upper="3.141592653589793" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="shoulder_abduction_l" type="revolute">
    <parent link="shoulder_link_l" />
    <child link="humerus_l" />
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.7853981633974483" upper="3.141592653589793" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="elbow_flexion_l" type="revolute">
    <parent link="humerus_l" />
    <child link="forearm_l" />
    <origin xyz="0.28315623205054563 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="0.0" upper="2.6179938779914944" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="wrist_deviation_l" type="revolute">
    <parent link="forearm_l" />
    <child link="wrist_link_l" />
    <origin xyz="0.2702900631820792 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.3490658503988659" upper="0.5235987755982988" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="wrist_flexion_l" type="revolute">
    <parent link="wrist_link_l" />
    <child link="hand_l" />
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.3962634015954636" upper="1.3962634015954636" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="finger_flexion_l" type="revolute">
    <parent link="hand_l" />
    <child link="fingers_l" />
    <origin xyz="0.0945 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.7853981633974483" upper="1.5707963267948966" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="arm_effector_l_fixed" type="fixed">
    <parent link="fingers_l" />
    <child link="arm_effector_l" />
    <origin xyz="0.0945 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="shoulder_l_fixed" type="fixed">
    <parent link="humerus_l" />
    <child link="shoulder_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="elbow_l_fixed" type="fixed">
    <parent link="forearm_l" />
    <child link="elbow_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="wrist_l_fixed" type="fixed">
    <parent link="hand_l" />
    <child link="wrist_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="finger_l_fixed" type="fixed">
    <parent link="fingers_l" />
    <child link="finger_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="humerus_com_l_fixed" type="fixed">
    <parent link="humerus_l" />
    <child link="humerus_com_l" />
    <origin xyz="0.16343777713957494 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="forearm_com_l_fixed" type="fixed">
    <parent link="forearm_l" />
    <child link="forearm_com_l" />
    <origin xyz="0.12363067489948303 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="hand_com_l_fixed" type="fixed">
    <parent link="hand_l" />
    <child link="hand_com_l" />
    <origin xyz="0.06845002871912692 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="thesis_0_leg_l_fixed" type="fixed">
    <parent link="root" />
    <child link="thesis_0_leg_l" />
    <origin xyz="0.0 0.09197999999999999 0.0" rpy="0.0 1.5707963267948966 0.0" />
  </joint>
  <joint name="hip_flexion_l" type="revolute">
    <parent link="thesis_0_leg_l" />
    <child link="hip_flexion_link_l" />
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit lower="-0.5235987755982988" upper="2.0943951023931953" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="hip_adduction_l" type="revolute">
    <parent link="hip_flexion_link_l" />
    <child link="hip_adduction_link_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 1.0 0.0" />
    <limit lower="-0.7853981633974483" upper="0.5235987755982988" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="hip_rotation_l" type="revolute">
    <parent link="hip_adduction_link_l" />
    <child link="thigh_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="1.0 0.0 0.0" />
    <limit lower="-0.6981317007977318" upper="0.6981317007977318" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="knee_flexion_l" type="revolute">
    <parent link="thigh_l" />
    <child link="shank_l" />
    <origin xyz="0.4243825387708213 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.17453292519943295" upper="2.356194490192345" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="ankle_inversion_l" type="revolute">
    <parent link="shank_l" />
    <child link="ankle_link_l" />
    <origin xyz="0.4362435381964388 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit lower="-0.2617993877991494" upper="0.6108652381980153" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="ankle_dorsiflexion_l" type="revolute">
    <parent link="ankle_link_l" />
    <child link="foot_l" />
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 -1.5707963267948966 0.0" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit lower="-0.8726646259971648" upper="0.8726646259971648" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="toe_extension_l" type="revolute">
    <parent link="foot_l" />
    <child link="toes_l" />
    <origin xyz="0.12971711659965537 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 -1.0" />
    <limit lower="-0.6981317007977318" upper="1.2217304763960306" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="leg_effector_l_fixed" type="fixed">
    <parent link="toes_l" />
    <child link="leg_effector_l" />
    <origin xyz="0.12971711659965537 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="hip_l_fixed" type="fixed">
    <parent link="thigh_l" />
    <child link="hip_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="knee_l_fixed" type="fixed">
    <parent link="shank_l" />
    <child link="knee_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="ankle_l_fixed" type="fixed">
    <parent link="foot_l" />
    <child link="ankle_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="toe_l_fixed" type="fixed">
    <parent link="toes_l" />
    <child link="toe_l" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="thigh_com_l_fixed" type="fixed">
    <parent link="thigh_l" />
    <child link="thigh_com_l" />
    <origin xyz="0.17378464962665133 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="shank_com_l_fixed" type="fixed">
    <parent link="shank_l" />
    <child link="shank_com_l" />
    <origin xyz="0.19452099368179207 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="foot_com_l_fixed" type="fixed">
    <parent link="foot_l" />
    <child link="foot_com_l" />
    <origin xyz="0.1145402139574957 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="pelvis_fixed" type="fixed">
    <parent link="root" />
    <child link="pelvis" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="floor_fixed" type="fixed">
    <parent link="root" />
    <child link="floor" />
    <origin xyz="0.0 0.0 -0.9288760769672602" rpy="0.0 0.0 0.0" />
  </joint>
</robot>
