<?xml version="1.0" encoding="utf-8"?>
<!-- elbow model of subject 'default' (height 1.75 m, mass 75.0 kg, male), anthropometric table deLeva1996. Generated; do not edit. Regenerate with: humanbody regenerate -->
<robot name="elbow_default">
  <mujoco>
    <compiler fusestatic="false" discardvisual="false" />
  </mujoco>
  <humanbody kind="arm3" effector="effector" side="right">
    <provenance key="generator" value="humanbody 0.1.0" />
    <provenance key="chain" value="arm3" />
    <provenance key="subject" value="default" />
    <provenance key="height_m" value="1.75" />
    <provenance key="mass_kg" value="75.0" />
    <provenance key="sex" value="male" />
    <provenance key="measured_lengths_m" value="none" />
    <provenance key="table" value="deLeva1996" />
    <provenance key="table_grade" value="A" />
    <provenance key="table_citation" value="de Leva P. (1996). Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters. Journal of Biomechanics 29(9): 1223-1230." />
    <length name="humerus" value="0.28315623205054563" />
    <length name="insertion" value="0.05222702697147022" />
    <length name="ulna" value="0.2702900631820792" />
    <muscle name="biceps_brevis" origin="biceps_brevis_origin" insertion="biceps_brevis_insertion" source="HolzbaurEtAl2005" />
    <muscle name="BIClong" origin="BIClong_P1" insertion="BIClong_P9" source="Arm26Elbow" via="BIClong_P2 BIClong_P3 BIClong_P4 BIClong_P5 BIClong_P6 BIClong_P7 BIClong_P8" />
    <muscle name="BICshort" origin="BICshort_P1" insertion="BICshort_P6" source="Arm26Elbow" via="BICshort_P2 BICshort_P3 BICshort_P4 BICshort_P5" />
    <muscle name="BRA" origin="BRA_P1" insertion="BRA_P2" source="Arm26Elbow" wraps="TRI" wrap_sense="-1" />
    <muscle name="BRD" origin="BRD_P1" insertion="BRD_P3" source="Arm26Elbow" via="BRD_P2" />
    <muscle name="TRIlong" origin="TRIlong_P1" insertion="TRIlong_P5" source="Arm26Elbow" via="TRIlong_P2 TRIlong_P3 TRIlong_P4" wraps="TRI" wrap_sense="1" />
    <muscle name="TRIlat" origin="TRIlat_P1" insertion="TRIlat_P5" source="Arm26Elbow" via="TRIlat_P2 TRIlat_P3 TRIlat_P4" wraps="TRI" wrap_sense="1" />
    <muscle name="TRImed" origin="TRImed_P1" insertion="TRImed_P5" source="Arm26Elbow" via="TRImed_P2 TRImed_P3 TRImed_P4" wraps="TRI" wrap_sense="1" />
    <wrap name="TRI" frame="TRI_wrap" radius="0.015600894327853755" source="Arm26Elbow" />
  </humanbody>
  <link name="root" />
  <link name="thesis_0" />
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0.0 0.0 0.0" rpy="0 0 0" />
      <mass value="1e-05" />
      <inertia ixx="1e-10" ixy="0.0" ixz="0.0" iyy="1e-10" iyz="0.0" izz="1e-10" />
    </inertial>
  </link>
  <link name="humerus">
    <inertial>
      <origin xyz="0.16343777713957494 0.0 0.0" rpy="0 0 0" />
      <mass value="2.0324999999999998" />
      <inertia ixx="0.004068150182854756" ixy="0.0" ixz="0.0" iyy="0.011791997091073269" iyz="0.0" izz="0.01323648047598051" />
    </inertial>
    <visual name="humerus_visual_0">
      <origin xyz="0.14157811602527282 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.06327005461454249" length="0.28315623205054563" />
      </geometry>
      <material name="humerus_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="humerus_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.03796203276872549" />
      </geometry>
      <material name="humerus_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="forearm">
    <inertial>
      <origin xyz="0.18247226430354183 0.0 0.0" rpy="0 0 0" />
      <mass value="1.6724999999999999" />
      <inertia ixx="0.001851889758674381" ixy="0.0" ixz="0.0" iyy="0.023494972802305943" iyz="0.0" izz="0.022516059396860612" />
    </inertial>
    <visual name="forearm_visual_0">
      <origin xyz="0.1351450315910396 0.0 0.0" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <cylinder radius="0.04625199264834005" length="0.2702900631820792" />
      </geometry>
      <material name="forearm_material_0">
        <color rgba="0.89 0.85 0.78 1.0" />
      </material>
    </visual>
    <visual name="forearm_visual_1">
      <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
      <geometry>
        <sphere radius="0.02775119558900403" />
      </geometry>
      <material name="forearm_material_1">
        <color rgba="0.75 0.2 0.2 1.0" />
      </material>
    </visual>
  </link>
  <link name="effector" />
  <link name="shoulder" />
  <link name="elbow" />
  <link name="humerus_com" />
  <link name="forearm_com" />
  <link name="hand_com" />
  <link name="biceps_brevis_origin" />
  <link name="biceps_brevis_insertion" />
  <link name="BIClong_P1" />
  <link name="BIClong_P2" />
  <link name="BIClong_P3" />
  <link name="BIClong_P4" />
  <link name="BIClong_P5" />
  <link name="BIClong_P6" />
  <link name="BIClong_P7" />
  <link name="BIClong_P8" />
  <link name="BIClong_P9" />
  <link name="BICshort_P1" />
  <link name="BICshort_P2" />
  <link name="BICshort_P3" />
  <link name="BICshort_P4" />
  <link name="BICshort_P5" />
  <link name="BICshort_P6" />
  <link name="BRA_P1" />
  <link name="BRA_P2" />
  <link name="BRD_P1" />
  <link name="BRD_P2" />
  <link name="BRD_P3" />
  <link name="TRIlong_P1" />
  <link name="TRIlong_P2" />
  <link name="TRIlong_P3" />
  <link name="TRIlong_P4" />
  <link name="TRIlong_P5" />
  <link name="TRIlat_P1" />
  <link name="TRIlat_P2" />
  <link name="TRIlat_P3" />
  <link name="TRIlat_P4" />
  <link name="TRIlat_P5" />
  <link name="TRImed_P1" />
  <link name="TRImed_P2" />
  <link name="TRImed_P3" />
  <link name="TRImed_P4" />
  <link name="TRImed_P5" />
  <link name="TRI_wrap" />
  <joint name="thesis_0_fixed" type="fixed">
    <parent link="root" />
    <child link="thesis_0" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 1.5707963267948966 0.0" />
  </joint>
  <joint name="shoulder_flexion_r" type="revolute">
    <parent link="thesis_0" />
    <child link="shoulder_link" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-1.0471975511965976" upper="3.141592653589793" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="shoulder_abduction_r" type="revolute">
    <parent link="shoulder_link" />
    <child link="humerus" />
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="-0.7853981633974483" upper="3.141592653589793" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="elbow_flexion_r" type="revolute">
    <parent link="humerus" />
    <child link="forearm" />
    <origin xyz="0.28315623205054563 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
    <axis xyz="0.0 0.0 1.0" />
    <limit lower="0.0" upper="2.792526803190927" effort="1000.0" velocity="20.0" />
  </joint>
  <joint name="effector_fixed" type="fixed">
    <parent link="forearm" />
    <child link="effector" />
    <origin xyz="0.05222702697147022 0.0 0.0" rpy="-1.5707963267948966 0.0 0.0" />
  </joint>
  <joint name="shoulder_fixed" type="fixed">
    <parent link="humerus" />
    <child link="shoulder" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="elbow_fixed" type="fixed">
    <parent link="forearm" />
    <child link="elbow" />
    <origin xyz="0.0 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="humerus_com_fixed" type="fixed">
    <parent link="humerus" />
    <child link="humerus_com" />
    <origin xyz="0.16343777713957494 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="forearm_com_fixed" type="fixed">
    <parent link="forearm" />
    <child link="forearm_com" />
    <origin xyz="0.18247226430354183 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="hand_com_fixed" type="fixed">
    <parent link="forearm" />
    <child link="hand_com" />
    <origin xyz="0.33874009190120613 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="biceps_brevis_origin_fixed" type="fixed">
    <parent link="thesis_0" />
    <child link="biceps_brevis_origin" />
    <origin xyz="0.005173983455569157 0.021650830957202764 -0.03434706531239412" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="biceps_brevis_insertion_fixed" type="fixed">
    <parent link="forearm" />
    <child link="biceps_brevis_insertion" />
    <origin xyz="0.05222702697147022 0.0 0.0" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P1_fixed" type="fixed">
    <parent link="thesis_0" />
    <child link="BIClong_P1" />
    <origin xyz="-0.010208835225789302 -0.021148962373196745 -0.02149998249557347" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P2_fixed" type="fixed">
    <parent link="thesis_0" />
    <child link="BIClong_P2" />
    <origin xyz="-0.02038841877471388 -0.011115637208595798 -0.01327051073763061" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P3_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BIClong_P3" />
    <origin xyz="-0.017482752206151142 0.022016762120183612 -0.014830600170415974" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P4_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BIClong_P4" />
    <origin xyz="0.004982535625958295 0.0237036088193828 -0.017238988232278398" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P5_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BIClong_P5" />
    <origin xyz="0.027564830165526633 0.013319263532405144 -0.007166660831857819" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P6_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BIClong_P6" />
    <origin xyz="0.07543032407517289 0.010384345286977655 -0.004465756001348137" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P7_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BIClong_P7" />
    <origin xyz="0.11822552732826672 0.012227200929455381 -0.010657360937715096" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P8_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BIClong_P8" />
    <origin xyz="0.17102480406909676 0.005850335372945158 -0.016283433454697356" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BIClong_P9_fixed" type="fixed">
    <parent link="forearm" />
    <child link="BIClong_P9" />
    <origin xyz="0.047182954782802704 0.0073226697751363565 0.021246467962745832" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BICshort_P1_fixed" type="fixed">
    <parent link="thesis_0" />
    <child link="BICshort_P1" />
    <origin xyz="0.005177546805056465 0.021665741997806905 -0.03437072031605281" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BICshort_P2_fixed" type="fixed">
    <parent link="thesis_0" />
    <child link="BICshort_P2" />
    <origin xyz="0.032215846787018006 0.010208835225789303 -0.02430814347458714" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BICshort_P3_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BICshort_P3" />
    <origin xyz="0.07387023464238751 0.0012578221051832085 -0.0049435333901386574" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BICshort_P4_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BICshort_P4" />
    <origin xyz="0.11822552732826672 0.001472334402191199 -0.010657360937715096" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BICshort_P5_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BICshort_P5" />
    <origin xyz="0.17102480406909676 0.005850335372945158 -0.016283433454697356" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BICshort_P6_fixed" type="fixed">
    <parent link="forearm" />
    <child link="BICshort_P6" />
    <origin xyz="0.047182954782802704 0.0073226697751363565 0.021246467962745832" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BRA_P1_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BRA_P1" />
    <origin xyz="0.16956222022586048 0.008482986290770479 -0.0006825391268436011" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BRA_P2_fixed" type="fixed">
    <parent link="forearm" />
    <child link="BRA_P2" />
    <origin xyz="0.02330383590223155 -0.0031201788655707513 0.0008775503059417737" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BRD_P1_fixed" type="fixed">
    <parent link="humerus" />
    <child link="BRD_P1" />
    <origin xyz="0.1946504084168403 0.014167562161482192 0.01550338873830467" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BRD_P2_fixed" type="fixed">
    <parent link="forearm" />
    <child link="BRD_P2" />
    <origin xyz="0.1354547650015902 0.0352677717399044 0.042073661890430596" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="BRD_P3_fixed" type="fixed">
    <parent link="forearm" />
    <child link="BRD_P3" />
    <origin xyz="0.2267004957016249 0.04124486437926336 0.04134236996881245" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlong_P1_fixed" type="fixed">
    <parent link="thesis_0" />
    <child link="TRIlong_P1" />
    <origin xyz="0.006562126176653485 -0.035204393106697485 -0.02220202274032689" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlong_P2_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRIlong_P2" />
    <origin xyz="0.11155614500310926 0.005518816368478266 0.032410857966116174" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlong_P3_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRIlong_P3" />
    <origin xyz="0.22072340306226587 0.00012675726641381166 0.03699362067492322" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlong_P4_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRIlong_P4" />
    <origin xyz="0.2608957059564893 0.00021451229700798885 0.022943065220899932" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlong_P5_fixed" type="fixed">
    <parent link="forearm" />
    <child link="TRIlong_P5" />
    <origin xyz="-0.010199084666834392 -0.021353724111249826 -0.0007605435984828705" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlat_P1_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRIlat_P1" />
    <origin xyz="0.12330556854377409 0.016166426747238456 0.011788425776484493" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlat_P2_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRIlat_P2" />
    <origin xyz="0.14165612049691206 0.021041706224692754 0.028803151152799994" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlat_P3_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRIlat_P3" />
    <origin xyz="0.22072340306226587 0.00012675726641381166 0.03699362067492322" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlat_P4_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRIlat_P4" />
    <origin xyz="0.2608957059564893 0.00021451229700798885 0.022943065220899932" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRIlat_P5_fixed" type="fixed">
    <parent link="forearm" />
    <child link="TRIlat_P5" />
    <origin xyz="-0.010199084666834392 -0.021353724111249826 -0.0007605435984828705" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRImed_P1_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRImed_P1" />
    <origin xyz="0.13353390488747321 0.0031591811013903853 0.014118809366707648" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRImed_P2_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRImed_P2" />
    <origin xyz="0.14761371201836124 0.0014625838432362891 0.031309044804211504" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRImed_P3_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRImed_P3" />
    <origin xyz="0.22072340306226587 0.00012675726641381166 0.03699362067492322" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRImed_P4_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRImed_P4" />
    <origin xyz="0.2608957059564893 0.00021451229700798885 0.022943065220899932" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRImed_P5_fixed" type="fixed">
    <parent link="forearm" />
    <child link="TRImed_P5" />
    <origin xyz="-0.010199084666834392 -0.021353724111249826 -0.0007605435984828705" rpy="0.0 0.0 0.0" />
  </joint>
  <joint name="TRI_wrap_fixed" type="fixed">
    <parent link="humerus" />
    <child link="TRI_wrap" />
    <origin xyz="0.2846188158937819 0.0052653018356506424 0.0032176844551198374" rpy="-1.5707963267948966 0.0 0.0" />
  </joint>
</robot>
