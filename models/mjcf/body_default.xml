<?xml version="1.0" encoding="utf-8"?>
<!-- body model of subject 'default' (height 1.75 m, mass 75.0 kg, male), anthropometric table deLeva1996, exported to mjcf. Generated; do not edit. Regenerate with: humanbody regenerate -->
<mujoco model="body_default">
  <compiler angle="radian" eulerseq="XYZ" inertiafromgeom="false" balanceinertia="false" boundmass="0" boundinertia="0" autolimits="true" fusestatic="false" discardvisual="false">
    <lengthrange mode="none" />
  </compiler>
  <option gravity="0 0 -9.81" />
  <worldbody>
    <site name="root" pos="0 0 0" />
    <body name="thesis_0" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
      <site name="thesis_0" pos="0 0 0" />
      <body name="lumbar_extension_link" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
        <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
        <joint name="lumbar_extension" type="hinge" axis="0.0 -1.0 0.0" pos="0 0 0" range="-1.3962634015954636 0.4363323129985824" />
        <site name="lumbar_extension_link" pos="0 0 0" />
        <body name="lumbar_bending_link" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
          <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
          <joint name="lumbar_bending" type="hinge" axis="1.0 0.0 0.0" pos="0 0 0" range="-0.6108652381980153 0.6108652381980153" />
          <site name="lumbar_bending_link" pos="0 0 0" />
          <body name="trunk" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
            <inertial pos="0.0 0.0 0.29480580413555424" mass="32.59484" fullinertia="1.2893572572980205 1.1218798271042703 0.339902316044406 0.0 0.0 0.0" />
            <joint name="lumbar_rotation" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.7853981633974483 0.7853981633974483" />
            <site name="trunk" pos="0 0 0" />
            <geom name="trunk_visual_0" type="cylinder" size="0.14441677184745766 0.26732481332567487" pos="0.0 0.0 0.26732481332567487" euler="0.0 0.0 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <geom name="trunk_visual_1" type="sphere" size="0.043325031554237295" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <site name="spring_k1" pos="0 0 0.29480580413555424" />
            <body name="neck" pos="0.0 0.0 0.5346496266513497" euler="0.0 0.0 0.0">
              <inertial pos="0.0 0.0 0.0455" mass="1.3184265000000002" fullinertia="0.00181830241403125 0.00181830241403125 0.0018169565203125003 0.0 0.0 0.0" />
              <joint name="neck_flexion" type="hinge" axis="0.0 1.0 0.0" pos="0 0 0" range="-0.9599310885968813 1.5707963267948966" />
              <site name="neck" pos="0 0 0" />
              <geom name="neck_visual_0" type="cylinder" size="0.0525 0.0455" pos="0.0 0.0 0.0455" euler="0.0 0.0 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
              <geom name="neck_visual_1" type="sphere" size="0.042" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
              <site name="spring_k2" pos="0 0 0.0455" />
              <body name="head" pos="0.0 0.0 0.091" euler="0.0 0.0 0.0">
                <inertial pos="0.0 0.0 0.11375" mass="3.8865734999999995" fullinertia="0.020115446970937496 0.020115446970937496 0.020115446970937496 0.0 0.0 0.0" />
                <joint name="head_flexion" type="hinge" axis="0.0 1.0 0.0" pos="0 0 0" range="-0.9599310885968813 1.5707963267948966" />
                <site name="head" pos="0 0 0" />
                <geom name="head_visual_0" type="sphere" size="0.11375" pos="0.0 0.0 0.11375" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                <site name="spring_k3" pos="0 0 0.11375" />
                <body name="effector" pos="0.0 0.0 0.2275" euler="0.0 0.0 0.0">
                  <site name="effector" pos="0 0 0" />
                </body>
                <body name="atlanto_occipital" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                  <site name="atlanto_occipital" pos="0 0 0" />
                </body>
                <body name="head_com" pos="0.0 0.0 0.11375" euler="0.0 0.0 0.0">
                  <site name="head_com" pos="0 0 0" />
                </body>
              </body>
              <body name="cervicale" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                <site name="cervicale" pos="0 0 0" />
              </body>
              <body name="neck_com" pos="0.0 0.0 0.0455" euler="0.0 0.0 0.0">
                <site name="neck_com" pos="0 0 0" />
              </body>
            </body>
            <body name="lumbosacral" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="lumbosacral" pos="0 0 0" />
            </body>
            <body name="trunk_com" pos="0.0 0.0 0.29480580413555424" euler="0.0 0.0 0.0">
              <site name="trunk_com" pos="0 0 0" />
            </body>
            <body name="thesis_0_arm_r" pos="0.0 -0.18025 0.5346496266513497" euler="1.5707963267948966 1.5707963267948966 0.0">
              <site name="thesis_0_arm_r" pos="0 0 0" />
              <body name="shoulder_link_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                <joint name="shoulder_flexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-1.0471975511965976 3.141592653589793" />
                <site name="shoulder_link_r" pos="0 0 0" />
                <body name="humerus_r" pos="0.0 0.0 0.0" euler="1.5707963267948966 0.0 0.0">
                  <inertial pos="0.16343777713957494 0.0 0.0" mass="2.0324999999999998" fullinertia="0.004068150182854756 0.011791997091073269 0.01323648047598051 0.0 0.0 0.0" />
                  <joint name="shoulder_abduction_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.7853981633974483 3.141592653589793" />
                  <site name="humerus_r" pos="0 0 0" />
                  <geom name="humerus_r_visual_0" type="cylinder" size="0.06327005461454249 0.14157811602527282" pos="0.14157811602527282 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <geom name="humerus_r_visual_1" type="sphere" size="0.03796203276872549" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <body name="forearm_r" pos="0.28315623205054563 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
                    <inertial pos="0.12363067489948303 0.0 0.0" mass="1.2149999999999999" fullinertia="0.0012995924455448263 0.006761679812295794 0.006233445767938354 0.0 0.0 0.0" />
                    <joint name="elbow_flexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="0.0 2.6179938779914944" />
                    <site name="forearm_r" pos="0 0 0" />
                    <geom name="forearm_r_visual_0" type="cylinder" size="0.04625199264834005 0.1351450315910396" pos="0.1351450315910396 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <geom name="forearm_r_visual_1" type="sphere" size="0.02775119558900403" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <body name="wrist_link_r" pos="0.2702900631820792 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
                      <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                      <joint name="wrist_deviation_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.3490658503988659 0.5235987755982988" />
                      <site name="wrist_link_r" pos="0 0 0" />
                      <body name="hand_r" pos="0.0 0.0 0.0" euler="1.5707963267948966 0.0 0.0">
                        <inertial pos="0.06845002871912692 0.0 0.0" mass="0.4575" fullinertia="0.0005522973131295546 0.0013545762995334993 0.000903896938445605 0.0 0.0 0.0" />
                        <joint name="wrist_flexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-1.3962634015954636 1.3962634015954636" />
                        <site name="hand_r" pos="0 0 0" />
                        <geom name="hand_r_visual_0" type="box" size="0.04725 0.01228417295655895 0.0491366918262358" pos="0.04725 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                        <geom name="hand_r_visual_1" type="sphere" size="0.01228417295655895" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                        <body name="fingers_r" pos="0.0945 0.0 0.0" euler="0.0 0.0 0.0">
                          <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                          <joint name="finger_flexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.7853981633974483 1.5707963267948966" />
                          <site name="fingers_r" pos="0 0 0" />
                          <geom name="fingers_r_visual_0" type="box" size="0.04725 0.01228417295655895 0.03930935346098864" pos="0.04725 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                          <geom name="fingers_r_visual_1" type="sphere" size="0.01228417295655895" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                          <body name="arm_effector_r" pos="0.0945 0.0 0.0" euler="0.0 0.0 0.0">
                            <site name="arm_effector_r" pos="0 0 0" />
                          </body>
                          <body name="finger_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                            <site name="finger_r" pos="0 0 0" />
                          </body>
                        </body>
                        <body name="wrist_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                          <site name="wrist_r" pos="0 0 0" />
                        </body>
                        <body name="hand_com_r" pos="0.06845002871912692 0.0 0.0" euler="0.0 0.0 0.0">
                          <site name="hand_com_r" pos="0 0 0" />
                        </body>
                      </body>
                    </body>
                    <body name="elbow_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="elbow_r" pos="0 0 0" />
                    </body>
                    <body name="forearm_com_r" pos="0.12363067489948303 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="forearm_com_r" pos="0 0 0" />
                    </body>
                  </body>
                  <body name="shoulder_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="shoulder_r" pos="0 0 0" />
                  </body>
                  <body name="humerus_com_r" pos="0.16343777713957494 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="humerus_com_r" pos="0 0 0" />
                  </body>
                </body>
              </body>
            </body>
            <body name="thesis_0_arm_l" pos="0.0 0.18025 0.5346496266513497" euler="1.5707963267948966 1.5707963267948966 0.0">
              <site name="thesis_0_arm_l" pos="0 0 0" />
              <body name="shoulder_link_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                <joint name="shoulder_flexion_l" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-1.0471975511965976 3.141592653589793" />
                <site name="shoulder_link_l" pos="0 0 0" />
                <body name="humerus_l" pos="0.0 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
                  <inertial pos="0.16343777713957494 0.0 0.0" mass="2.0324999999999998" fullinertia="0.004068150182854756 0.011791997091073269 0.01323648047598051 0.0 0.0 0.0" />
                  <joint name="shoulder_abduction_l" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.7853981633974483 3.141592653589793" />
                  <site name="humerus_l" pos="0 0 0" />
                  <geom name="humerus_l_visual_0" type="cylinder" size="0.06327005461454249 0.14157811602527282" pos="0.14157811602527282 0.0 0.0" euler="0.0 -1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <geom name="humerus_l_visual_1" type="sphere" size="0.03796203276872549" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <body name="forearm_l" pos="0.28315623205054563 0.0 0.0" euler="1.5707963267948966 0.0 0.0">
                    <inertial pos="0.12363067489948303 0.0 0.0" mass="1.2149999999999999" fullinertia="0.0012995924455448263 0.006761679812295794 0.006233445767938354 0.0 0.0 0.0" />
                    <joint name="elbow_flexion_l" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="0.0 2.6179938779914944" />
                    <site name="forearm_l" pos="0 0 0" />
                    <geom name="forearm_l_visual_0" type="cylinder" size="0.04625199264834005 0.1351450315910396" pos="0.1351450315910396 0.0 0.0" euler="0.0 -1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <geom name="forearm_l_visual_1" type="sphere" size="0.02775119558900403" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <body name="wrist_link_l" pos="0.2702900631820792 0.0 0.0" euler="1.5707963267948966 0.0 0.0">
                      <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                      <joint name="wrist_deviation_l" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.3490658503988659 0.5235987755982988" />
                      <site name="wrist_link_l" pos="0 0 0" />
                      <body name="hand_l" pos="0.0 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
                        <inertial pos="0.06845002871912692 0.0 0.0" mass="0.4575" fullinertia="0.0005522973131295546 0.0013545762995334993 0.000903896938445605 0.0 0.0 0.0" />
                        <joint name="wrist_flexion_l" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-1.3962634015954636 1.3962634015954636" />
                        <site name="hand_l" pos="0 0 0" />
                        <geom name="hand_l_visual_0" type="box" size="0.04725 0.01228417295655895 0.0491366918262358" pos="0.04725 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                        <geom name="hand_l_visual_1" type="sphere" size="0.01228417295655895" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                        <body name="fingers_l" pos="0.0945 0.0 0.0" euler="0.0 0.0 0.0">
                          <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                          <joint name="finger_flexion_l" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.7853981633974483 1.5707963267948966" />
                          <site name="fingers_l" pos="0 0 0" />
                          <geom name="fingers_l_visual_0" type="box" size="0.04725 0.01228417295655895 0.03930935346098864" pos="0.04725 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                          <geom name="fingers_l_visual_1" type="sphere" size="0.01228417295655895" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                          <body name="arm_effector_l" pos="0.0945 0.0 0.0" euler="0.0 0.0 0.0">
                            <site name="arm_effector_l" pos="0 0 0" />
                          </body>
                          <body name="finger_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                            <site name="finger_l" pos="0 0 0" />
                          </body>
                        </body>
                        <body name="wrist_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                          <site name="wrist_l" pos="0 0 0" />
                        </body>
                        <body name="hand_com_l" pos="0.06845002871912692 0.0 0.0" euler="0.0 0.0 0.0">
                          <site name="hand_com_l" pos="0 0 0" />
                        </body>
                      </body>
                    </body>
                    <body name="elbow_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="elbow_l" pos="0 0 0" />
                    </body>
                    <body name="forearm_com_l" pos="0.12363067489948303 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="forearm_com_l" pos="0 0 0" />
                    </body>
                  </body>
                  <body name="shoulder_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="shoulder_l" pos="0 0 0" />
                  </body>
                  <body name="humerus_com_l" pos="0.16343777713957494 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="humerus_com_l" pos="0 0 0" />
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="thesis_0_leg_r" pos="0.0 -0.09197999999999999 0.0" euler="0.0 1.5707963267948966 0.0">
      <site name="thesis_0_leg_r" pos="0 0 0" />
      <body name="hip_flexion_link_r" pos="0.0 0.0 0.0" euler="1.5707963267948966 0.0 0.0">
        <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
        <joint name="hip_flexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.5235987755982988 2.0943951023931953" />
        <site name="hip_flexion_link_r" pos="0 0 0" />
        <body name="hip_adduction_link_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
          <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
          <joint name="hip_adduction_r" type="hinge" axis="0.0 1.0 0.0" pos="0 0 0" range="-0.7853981633974483 0.5235987755982988" />
          <site name="hip_adduction_link_r" pos="0 0 0" />
          <body name="thigh_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
            <inertial pos="0.17378464962665133 0.0 0.0" mass="10.620000000000001" fullinertia="0.04246313619487401 0.2070290673784676 0.2070290673784676 0.0 0.0 0.0" />
            <joint name="hip_rotation_r" type="hinge" axis="-1.0 0.0 0.0" pos="0 0 0" range="-0.6981317007977318 0.6981317007977318" />
            <site name="thigh_r" pos="0 0 0" />
            <geom name="thigh_r_visual_0" type="cylinder" size="0.08942496375263918 0.21219126938541066" pos="0.21219126938541066 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <geom name="thigh_r_visual_1" type="sphere" size="0.05365497825158351" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <body name="shank_r" pos="0.4243825387708213 0.0 0.0" euler="0.0 0.0 0.0">
              <inertial pos="0.19452099368179207 0.0 0.0" mass="3.2475" fullinertia="0.006556644294323336 0.04018718024680695 0.03831826778134991 0.0 0.0 0.0" />
              <joint name="knee_flexion_r" type="hinge" axis="0.0 0.0 -1.0" pos="0 0 0" range="-0.17453292519943295 2.356194490192345" />
              <site name="shank_r" pos="0 0 0" />
              <geom name="shank_r_visual_0" type="cylinder" size="0.06354497740614799 0.2181217690982194" pos="0.2181217690982194 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
              <geom name="shank_r_visual_1" type="sphere" size="0.038126986443688796" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
              <body name="ankle_link_r" pos="0.4362435381964388 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
                <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                <joint name="ankle_inversion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.2617993877991494 0.6108652381980153" />
                <site name="ankle_link_r" pos="0 0 0" />
                <body name="foot_r" pos="0.0 0.0 0.0" euler="1.5707963267948966 -1.5707963267948966 0.0">
                  <inertial pos="0.1145402139574957 0.0 0.0" mass="1.0275" fullinertia="0.0010633586423195141 0.004567753314682727 0.004151151307572115 0.0 0.0 0.0" />
                  <joint name="ankle_dorsiflexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.8726646259971648 0.8726646259971648" />
                  <site name="foot_r" pos="0 0 0" />
                  <geom name="foot_r_visual_0" type="box" size="0.06485855829982769 0.022747515490328434 0.04549503098065687" pos="0.06485855829982769 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <geom name="foot_r_visual_1" type="sphere" size="0.022747515490328434" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <body name="toes_r" pos="0.12971711659965537 0.0 0.0" euler="0.0 0.0 0.0">
                    <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                    <joint name="toe_extension_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.6981317007977318 1.2217304763960306" />
                    <site name="toes_r" pos="0 0 0" />
                    <geom name="toes_r_visual_0" type="box" size="0.06485855829982769 0.011373757745164217 0.04549503098065687" pos="0.06485855829982769 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <geom name="toes_r_visual_1" type="sphere" size="0.011373757745164217" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <body name="leg_effector_r" pos="0.12971711659965537 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="leg_effector_r" pos="0 0 0" />
                    </body>
                    <body name="toe_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="toe_r" pos="0 0 0" />
                    </body>
                  </body>
                  <body name="ankle_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="ankle_r" pos="0 0 0" />
                  </body>
                  <body name="foot_com_r" pos="0.1145402139574957 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="foot_com_r" pos="0 0 0" />
                  </body>
                </body>
              </body>
              <body name="knee_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                <site name="knee_r" pos="0 0 0" />
              </body>
              <body name="shank_com_r" pos="0.19452099368179207 0.0 0.0" euler="0.0 0.0 0.0">
                <site name="shank_com_r" pos="0 0 0" />
              </body>
            </body>
            <body name="hip_r" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="hip_r" pos="0 0 0" />
            </body>
            <body name="thigh_com_r" pos="0.17378464962665133 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="thigh_com_r" pos="0 0 0" />
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="thesis_0_leg_l" pos="0.0 0.09197999999999999 0.0" euler="0.0 1.5707963267948966 0.0">
      <site name="thesis_0_leg_l" pos="0 0 0" />
      <body name="hip_flexion_link_l" pos="0.0 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
        <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
        <joint name="hip_flexion_l" type="hinge" axis="0.0 0.0 -1.0" pos="0 0 0" range="-0.5235987755982988 2.0943951023931953" />
        <site name="hip_flexion_link_l" pos="0 0 0" />
        <body name="hip_adduction_link_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
          <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
          <joint name="hip_adduction_l" type="hinge" axis="0.0 1.0 0.0" pos="0 0 0" range="-0.7853981633974483 0.5235987755982988" />
          <site name="hip_adduction_link_l" pos="0 0 0" />
          <body name="thigh_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
            <inertial pos="0.17378464962665133 0.0 0.0" mass="10.620000000000001" fullinertia="0.04246313619487401 0.2070290673784676 0.2070290673784676 0.0 0.0 0.0" />
            <joint name="hip_rotation_l" type="hinge" axis="1.0 0.0 0.0" pos="0 0 0" range="-0.6981317007977318 0.6981317007977318" />
            <site name="thigh_l" pos="0 0 0" />
            <geom name="thigh_l_visual_0" type="cylinder" size="0.08942496375263918 0.21219126938541066" pos="0.21219126938541066 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <geom name="thigh_l_visual_1" type="sphere" size="0.05365497825158351" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <body name="shank_l" pos="0.4243825387708213 0.0 0.0" euler="0.0 0.0 0.0">
              <inertial pos="0.19452099368179207 0.0 0.0" mass="3.2475" fullinertia="0.006556644294323336 0.04018718024680695 0.03831826778134991 0.0 0.0 0.0" />
              <joint name="knee_flexion_l" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.17453292519943295 2.356194490192345" />
              <site name="shank_l" pos="0 0 0" />
              <geom name="shank_l_visual_0" type="cylinder" size="0.06354497740614799 0.2181217690982194" pos="0.2181217690982194 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
              <geom name="shank_l_visual_1" type="sphere" size="0.038126986443688796" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
              <body name="ankle_link_l" pos="0.4362435381964388 0.0 0.0" euler="1.5707963267948966 0.0 0.0">
                <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                <joint name="ankle_inversion_l" type="hinge" axis="0.0 0.0 -1.0" pos="0 0 0" range="-0.2617993877991494 0.6108652381980153" />
                <site name="ankle_link_l" pos="0 0 0" />
                <body name="foot_l" pos="0.0 0.0 0.0" euler="-1.5707963267948966 -1.5707963267948966 0.0">
                  <inertial pos="0.1145402139574957 0.0 0.0" mass="1.0275" fullinertia="0.0010633586423195141 0.004567753314682727 0.004151151307572115 0.0 0.0 0.0" />
                  <joint name="ankle_dorsiflexion_l" type="hinge" axis="0.0 0.0 -1.0" pos="0 0 0" range="-0.8726646259971648 0.8726646259971648" />
                  <site name="foot_l" pos="0 0 0" />
                  <geom name="foot_l_visual_0" type="box" size="0.06485855829982769 0.022747515490328434 0.04549503098065687" pos="0.06485855829982769 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <geom name="foot_l_visual_1" type="sphere" size="0.022747515490328434" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                  <body name="toes_l" pos="0.12971711659965537 0.0 0.0" euler="0.0 0.0 0.0">
                    <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
                    <joint name="toe_extension_l" type="hinge" axis="0.0 0.0 -1.0" pos="0 0 0" range="-0.6981317007977318 1.2217304763960306" />
                    <site name="toes_l" pos="0 0 0" />
                    <geom name="toes_l_visual_0" type="box" size="0.06485855829982769 0.011373757745164217 0.04549503098065687" pos="0.06485855829982769 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.93 0.76 0.64 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <geom name="toes_l_visual_1" type="sphere" size="0.011373757745164217" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
                    <body name="leg_effector_l" pos="0.12971711659965537 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="leg_effector_l" pos="0 0 0" />
                    </body>
                    <body name="toe_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                      <site name="toe_l" pos="0 0 0" />
                    </body>
                  </body>
                  <body name="ankle_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="ankle_l" pos="0 0 0" />
                  </body>
                  <body name="foot_com_l" pos="0.1145402139574957 0.0 0.0" euler="0.0 0.0 0.0">
                    <site name="foot_com_l" pos="0 0 0" />
                  </body>
                </body>
              </body>
              <body name="knee_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
                <site name="knee_l" pos="0 0 0" />
              </body>
              <body name="shank_com_l" pos="0.19452099368179207 0.0 0.0" euler="0.0 0.0 0.0">
                <site name="shank_com_l" pos="0 0 0" />
              </body>
            </body>
            <body name="hip_l" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="hip_l" pos="0 0 0" />
            </body>
            <body name="thigh_com_l" pos="0.17378464962665133 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="thigh_com_l" pos="0 0 0" />
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="pelvis" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
      <site name="pelvis" pos="0 0 0" />
    </body>
    <body name="floor" pos="0.0 0.0 -0.9288760769672602" euler="0.0 0.0 0.0">
      <site name="floor" pos="0 0 0" />
    </body>
    <site name="spring_k1_rest" pos="0.0 0.0 0.29480580413555424" />
    <site name="spring_k2_rest" pos="0.0 0.0 0.5801496266513497" />
    <site name="spring_k3_rest" pos="0.0 0.0 0.7393996266513497" />
  </worldbody>
  <actuator>
    <general name="spring_k1" site="spring_k1" refsite="spring_k1_rest" gear="1 0 0 0 0 0" gaintype="fixed" gainprm="0" biastype="affine" biasprm="0 -0.0 0" ctrllimited="false" />
    <general name="spring_k2" site="spring_k2" refsite="spring_k2_rest" gear="1 0 0 0 0 0" gaintype="fixed" gainprm="0" biastype="affine" biasprm="0 -0.0 0" ctrllimited="false" />
    <general name="spring_k3" site="spring_k3" refsite="spring_k3_rest" gear="1 0 0 0 0 0" gaintype="fixed" gainprm="0" biastype="affine" biasprm="0 -0.0 0" ctrllimited="false" />
  </actuator>
</mujoco>
