<?xml version="1.0" encoding="utf-8"?>
<!-- leg model of subject 'default' (height 1.75 m, mass 75.0 kg, male), anthropometric table deLeva1996, exported to mjcf. Generated; do not edit. Regenerate with: humanbody regenerate -->
<mujoco model="leg_default">
  <compiler angle="radian" eulerseq="XYZ" inertiafromgeom="false" balanceinertia="false" boundmass="0" boundinertia="0" autolimits="true" fusestatic="false" discardvisual="false">
    <lengthrange mode="none" />
  </compiler>
  <option gravity="0 0 -9.81" />
  <worldbody>
    <site name="root" pos="0 0 0" />
    <body name="thesis_0" pos="0.0 0.0 0.0" euler="0.0 1.5707963267948966 0.0">
      <site name="thesis_0" pos="0 0 0" />
      <body name="hip_flexion_link" pos="0.0 0.0 0.0" euler="1.5707963267948966 0.0 0.0">
        <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
        <joint name="hip_flexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.5235987755982988 2.0943951023931953" />
        <site name="hip_flexion_link" pos="0 0 0" />
        <body name="hip_adduction_link" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
          <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
          <joint name="hip_adduction_r" type="hinge" axis="0.0 1.0 0.0" pos="0 0 0" range="-0.7853981633974483 0.5235987755982988" />
          <site name="hip_adduction_link" pos="0 0 0" />
          <body name="thigh" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
            <inertial pos="0.17378464962665133 0.0 0.0" mass="10.620000000000001" fullinertia="0.04246313619487401 0.2070290673784676 0.2070290673784676 0.0 0.0 0.0" />
            <joint name="hip_rotation_r" type="hinge" axis="-1.0 0.0 0.0" pos="0 0 0" range="-0.6981317007977318 0.6981317007977318" />
            <site name="thigh" pos="0 0 0" />
            <geom name="thigh_visual_0" type="cylinder" size="0.08942496375263918 0.21219126938541066" pos="0.21219126938541066 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <geom name="thigh_visual_1" type="sphere" size="0.05365497825158351" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <body name="shank" pos="0.4243825387708213 0.0 0.0" euler="0.0 0.0 0.0">
              <inertial pos="0.19452099368179207 0.0 0.0" mass="3.2475" fullinertia="0.006556644294323336 0.04018718024680695 0.03831826778134991 0.0 0.0 0.0" />
              <joint name="knee_flexion_r" type="hinge" axis="0.0 0.0 -1.0" pos="0 0 0" range="-0.17453292519943295 2.356194490192345" />
              <site name="shank" pos="0 0 0" />
              <geom name="shank_visual_0" type="cylinder" size="0.06354497740614799 0.2181217690982194" pos="0.2181217690982194 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
              <geom name="shank_visual_1" type="sphere" size="0.038126986443688796" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
              <body name="ankle_link" pos="0.4362435381964388 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
                <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                <joint name="ankle_inversion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.2617993877991494 0.6108652381980153" />
                <site name="ankle_link" pos="0 0 0" />
                <body name="foot" pos="0.0 0.0 0.0" euler="1.5707963267948966 -1.5707963267948966 0.0">
                  <inertial pos="0.1145402139574957 0.0 0.0" mass="1.0275" fullinertia="0.0010633586423195141 0.004567753314682727 0.004151151307572115 0.0 0.0 0.0" />
                  <joint name="ankle_dorsiflexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.8726646259971648 0.8726646259971648" />
                  <site name="foot" pos="0 0 0" />
                  <geom name="foot_visual_0" type="box" size="0.06485855829982769 0.022747515490328434 0.04549503098065687" pos="0.06485855829982769 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <geom name="foot_visual_1" type="sphere" size="0.022747515490328434" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <body name="toes" pos="0.12971711659965537 0.0 0.0" euler="0.0 0.0 0.0">
                    <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                    <joint name="toe_extension_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.6981317007977318 1.2217304763960306" />
                    <site name="toes" pos="0 0 0" />
                    <geom name="toes_visual_0" type="box" size="0.06485855829982769 0.011373757745164217 0.04549503098065687" pos="0.06485855829982769 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <geom name="toes_visual_1" type="sphere" size="0.011373757745164217" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <body name="effector" pos="0.12971711659965537 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="effector" pos="0 0 0" />
                    </body>
                    <body name="toe" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="toe" pos="0 0 0" />
                    </body>
                  </body>
                  <body name="ankle" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="ankle" pos="0 0 0" />
                  </body>
                  <body name="foot_com" pos="0.1145402139574957 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="foot_com" pos="0 0 0" />
                  </body>
                </body>
              </body>
              <body name="knee" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                <site name="knee" pos="0 0 0" />
              </body>
              <body name="shank_com" pos="0.19452099368179207 0.0 0.0" euler="0.0 0.0 0.0">
                <site name="shank_com" pos="0 0 0" />
              </body>
            </body>
            <body name="hip" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="hip" pos="0 0 0" />
            </body>
            <body name="thigh_com" pos="0.17378464962665133 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="thigh_com" pos="0 0 0" />
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
