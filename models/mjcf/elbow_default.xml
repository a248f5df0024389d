<?xml version="1.0" encoding="utf-8"?>
<!-- elbow model of subject 'default' (height 1.75 m, mass 75.0 kg, male), anthropometric table deLeva1996, exported to mjcf. Generated; do not edit. Regenerate with: humanbody regenerate -->
<mujoco model="elbow_default">
  <compiler angle="radian" eulerseq="XYZ" inertiafromgeom="false" balanceinertia="false" boundmass="0" boundinertia="0" autolimits="true" fusestatic="false" discardvisual="false">
    <lengthrange mode="none" />
  </compiler>
  <option gravity="0 0 -9.81" />
  <worldbody>
    <site name="root" pos="0 0 0" />
    <body name="thesis_0" pos="0.0 0.0 0.0" euler="1.5707963267948966 1.5707963267948966 0.0">
      <site name="thesis_0" pos="0 0 0" />
      <body name="shoulder_link" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
        <inertial pos="0.0 0.0 0.0" mass="1e-05" fullinertia="1e-10 1e-10 1e-10 0.0 0.0 0.0" />
        <joint name="shoulder_flexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-1.0471975511965976 3.141592653589793" />
        <site name="shoulder_link" pos="0 0 0" />
        <body name="humerus" pos="0.0 0.0 0.0" euler="1.5707963267948966 0.0 0.0">
          <inertial pos="0.16343777713957494 0.0 0.0" mass="2.0324999999999998" fullinertia="0.004068150182854756 0.011791997091073269 0.01323648047598051 0.0 0.0 0.0" />
          <joint name="shoulder_abduction_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="-0.7853981633974483 3.141592653589793" />
          <site name="humerus" pos="0 0 0" />
          <geom name="humerus_visual_0" type="cylinder" size="0.06327005461454249 0.14157811602527282" pos="0.14157811602527282 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
          <geom name="humerus_visual_1" type="sphere" size="0.03796203276872549" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
          <body name="forearm" pos="0.28315623205054563 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
            <inertial pos="0.18247226430354183 0.0 0.0" mass="1.6724999999999999" fullinertia="0.001851889758674381 0.023494972802305943 0.022516059396860612 0.0 0.0 0.0" />
            <joint name="elbow_flexion_r" type="hinge" axis="0.0 0.0 1.0" pos="0 0 0" range="0.0 2.792526803190927" />
            <site name="forearm" pos="0 0 0" />
            <geom name="forearm_visual_0" type="cylinder" size="0.04625199264834005 0.1351450315910396" pos="0.1351450315910396 0.0 0.0" euler="0.0 1.5707963267948966 0.0" rgba="0.89 0.85 0.78 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <geom name="forearm_visual_1" type="sphere" size="0.02775119558900403" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0" rgba="0.75 0.2 0.2 1.0" contype="0" conaffinity="0" group="1" mass="0" />
            <body name="effector" pos="0.05222702697147022 0.0 0.0" euler="-1.5707963267948966 0.0 0.0">
              <site name="effector" pos="0 0 0" />
            </body>
            <body name="elbow" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="elbow" pos="0 0 0" />
            </body>
            <body name="forearm_com" pos="0.18247226430354183 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="forearm_com" pos="0 0 0" />
            </body>
            <body name="hand_com" pos="0.33874009190120613 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="hand_com" pos="0 0 0" />
            </body>
            <body name="biceps_brevis_insertion" pos="0.05222702697147022 0.0 0.0" euler="0.0 0.0 0.0">
              <site name="biceps_brevis_insertion" pos="0 0 0" />
            </body>
            <body name="BIClong_P9" pos="0.047182954782802704 0.0073226697751363565 0.021246467962745832" euler="0.0 0.0 0.0">
              <site name="BIClong_P9" pos="0 0 0" />
            </body>
            <body name="BICshort_P6" pos="0.047182954782802704 0.0073226697751363565 0.021246467962745832" euler="0.0 0.0 0.0">
              <site name="BICshort_P6" pos="0 0 0" />
            </body>
            <body name="BRA_P2" pos="0.02330383590223155 -0.0031201788655707513 0.0008775503059417737" euler="0.0 0.0 0.0">
              <site name="BRA_P2" pos="0 0 0" />
            </body>
            <body name="BRD_P2" pos="0.1354547650015902 0.0352677717399044 0.042073661890430596" euler="0.0 0.0 0.0">
              <site name="BRD_P2" pos="0 0 0" />
            </body>
            <body name="BRD_P3" pos="0.2267004957016249 0.04124486437926336 0.04134236996881245" euler="0.0 0.0 0.0">
              <site name="BRD_P3" pos="0 0 0" />
            </body>
            <body name="TRIlong_P5" pos="-0.010199084666834392 -0.021353724111249826 -0.0007605435984828705" euler="0.0 0.0 0.0">
              <site name="TRIlong_P5" pos="0 0 0" />
            </body>
            <body name="TRIlat_P5" pos="-0.010199084666834392 -0.021353724111249826 -0.0007605435984828705" euler="0.0 0.0 0.0">
              <site name="TRIlat_P5" pos="0 0 0" />
            </body>
            <body name="TRImed_P5" pos="-0.010199084666834392 -0.021353724111249826 -0.0007605435984828705" euler="0.0 0.0 0.0">
              <site name="TRImed_P5" pos="0 0 0" />
            </body>
          </body>
          <body name="shoulder" pos="0.0 0.0 0.0" euler="0.0 0.0 0.0">
            <site name="shoulder" pos="0 0 0" />
          </body>
          <body name="humerus_com" pos="0.16343777713957494 0.0 0.0" euler="0.0 0.0 0.0">
            <site name="humerus_com" pos="0 0 0" />
          </body>
          <body name="BIClong_P3" pos="-0.017482752206151142 0.022016762120183612 -0.014830600170415974" euler="0.0 0.0 0.0">
            <site name="BIClong_P3" pos="0 0 0" />
          </body>
          <body name="BIClong_P4" pos="0.004982535625958295 0.0237036088193828 -0.017238988232278398" euler="0.0 0.0 0.0">
            <site name="BIClong_P4" pos="0 0 0" />
          </body>
          <body name="BIClong_P5" pos="0.027564830165526633 0.013319263532405144 -0.007166660831857819" euler="0.0 0.0 0.0">
            <site name="BIClong_P5" pos="0 0 0" />
          </body>
          <body name="BIClong_P6" pos="0.07543032407517289 0.010384345286977655 -0.004465756001348137" euler="0.0 0.0 0.0">
            <site name="BIClong_P6" pos="0 0 0" />
          </body>
          <body name="BIClong_P7" pos="0.11822552732826672 0.012227200929455381 -0.010657360937715096" euler="0.0 0.0 0.0">
            <site name="BIClong_P7" pos="0 0 0" />
          </body>
          <body name="BIClong_P8" pos="0.17102480406909676 0.005850335372945158 -0.016283433454697356" euler="0.0 0.0 0.0">
            <site name="BIClong_P8" pos="0 0 0" />
          </body>
          <body name="BICshort_P3" pos="0.07387023464238751 0.0012578221051832085 -0.0049435333901386574" euler="0.0 0.0 0.0">
            <site name="BICshort_P3" pos="0 0 0" />
          </body>
          <body name="BICshort_P4" pos="0.11822552732826672 0.001472334402191199 -0.010657360937715096" euler="0.0 0.0 0.0">
            <site name="BICshort_P4" pos="0 0 0" />
          </body>
          <body name="BICshort_P5" pos="0.17102480406909676 0.005850335372945158 -0.016283433454697356" euler="0.0 0.0 0.0">
            <site name="BICshort_P5" pos="0 0 0" />
          </body>
          <body name="BRA_P1" pos="0.16956222022586048 0.008482986290770479 -0.0006825391268436011" euler="0.0 0.0 0.0">
            <site name="BRA_P1" pos="0 0 0" />
          </body>
          <body name="BRD_P1" pos="0.1946504084168403 0.014167562161482192 0.01550338873830467" euler="0.0 0.0 0.0">
            <site name="BRD_P1" pos="0 0 0" />
          </body>
          <body name="TRIlong_P2" pos="0.11155614500310926 0.005518816368478266 0.032410857966116174" euler="0.0 0.0 0.0">
            <site name="TRIlong_P2" pos="0 0 0" />
          </body>
          <body name="TRIlong_P3" pos="0.22072340306226587 0.00012675726641381166 0.03699362067492322" euler="0.0 0.0 0.0">
            <site name="TRIlong_P3" pos="0 0 0" />
          </body>
          <body name="TRIlong_P4" pos="0.2608957059564893 0.00021451229700798885 0.022943065220899932" euler="0.0 0.0 0.0">
            <site name="TRIlong_P4" pos="0 0 0" />
          </body>
          <body name="TRIlat_P1" pos="0.12330556854377409 0.016166426747238456 0.011788425776484493" euler="0.0 0.0 0.0">
            <site name="TRIlat_P1" pos="0 0 0" />
          </body>
          <body name="TRIlat_P2" pos="0.14165612049691206 0.021041706224692754 0.028803151152799994" euler="0.0 0.0 0.0">
            <site name="TRIlat_P2" pos="0 0 0" />
          </body>
          <body name="TRIlat_P3" pos="0.22072340306226587 0.00012675726641381166 0.03699362067492322" euler="0.0 0.0 0.0">
            <site name="TRIlat_P3" pos="0 0 0" />
          </body>
          <body name="TRIlat_P4" pos="0.2608957059564893 0.00021451229700798885 0.022943065220899932" euler="0.0 0.0 0.0">
            <site name="TRIlat_P4" pos="0 0 0" />
          </body>
          <body name="TRImed_P1" pos="0.13353390488747321 0.0031591811013903853 0.014118809366707648" euler="0.0 0.0 0.0">
            <site name="TRImed_P1" pos="0 0 0" />
          </body>
          <body name="TRImed_P2" pos="0.14761371201836124 0.0014625838432362891 0.031309044804211504" euler="0.0 0.0 0.0">
            <site name="TRImed_P2" pos="0 0 0" />
          </body>
          <body name="TRImed_P3" pos="0.22072340306226587 0.00012675726641381166 0.03699362067492322" euler="0.0 0.0 0.0">
            <site name="TRImed_P3" pos="0 0 0" />
          </body>
          <body name="TRImed_P4" pos="0.2608957059564893 0.00021451229700798885 0.022943065220899932" euler="0.0 0.0 0.0">
            <site name="TRImed_P4" pos="0 0 0" />
          </body>
          <body name="TRI_wrap" pos="0.2846188158937819 0.0052653018356506424 0.0032176844551198374" euler="-1.5707963267948966 0.0 0.0">
            <site name="TRI_wrap" pos="0 0 0" />
            <geom name="TRI" type="cylinder" size="0.015600894327853755 0.03120178865570751" rgba="0.3 0.6 0.9 0.4" contype="0" conaffinity="0" group="2" mass="0" />
            <site name="BRA_TRI_side" pos="0.0 0.03120178865570751 0.0" />
            <site name="TRIlong_TRI_side" pos="0.0 -0.03120178865570751 0.0" />
            <site name="TRIlat_TRI_side" pos="0.0 -0.03120178865570751 0.0" />
            <site name="TRImed_TRI_side" pos="0.0 -0.03120178865570751 0.0" />
          </body>
        </body>
      </body>
      <body name="biceps_brevis_origin" pos="0.005173983455569157 0.021650830957202764 -0.03434706531239412" euler="0.0 0.0 0.0">
        <site name="biceps_brevis_origin" pos="0 0 0" />
      </body>
      <body name="BIClong_P1" pos="-0.010208835225789302 -0.021148962373196745 -0.02149998249557347" euler="0.0 0.0 0.0">
        <site name="BIClong_P1" pos="0 0 0" />
      </body>
      <body name="BIClong_P2" pos="-0.02038841877471388 -0.011115637208595798 -0.01327051073763061" euler="0.0 0.0 0.0">
        <site name="BIClong_P2" pos="0 0 0" />
      </body>
      <body name="BICshort_P1" pos="0.005177546805056465 0.021665741997806905 -0.03437072031605281" euler="0.0 0.0 0.0">
        <site name="BICshort_P1" pos="0 0 0" />
      </body>
      <body name="BICshort_P2" pos="0.032215846787018006 0.010208835225789303 -0.02430814347458714" euler="0.0 0.0 0.0">
        <site name="BICshort_P2" pos="0 0 0" />
      </body>
      <body name="TRIlong_P1" pos="0.006562126176653485 -0.035204393106697485 -0.02220202274032689" euler="0.0 0.0 0.0">
        <site name="TRIlong_P1" pos="0 0 0" />
      </body>
    </body>
  </worldbody>
  <tendon>
    <spatial name="biceps_brevis">
      <site site="biceps_brevis_origin" />
      <site site="biceps_brevis_insertion" />
    </spatial>
    <spatial name="BIClong">
      <site site="BIClong_P1" />
      <site site="BIClong_P2" />
      <site site="BIClong_P3" />
      <site site="BIClong_P4" />
      <site site="BIClong_P5" />
      <site site="BIClong_P6" />
      <site site="BIClong_P7" />
      <site site="BIClong_P8" />
      <site site="BIClong_P9" />
    </spatial>
    <spatial name="BICshort">
      <site site="BICshort_P1" />
      <site site="BICshort_P2" />
      <site site="BICshort_P3" />
      <site site="BICshort_P4" />
      <site site="BICshort_P5" />
      <site site="BICshort_P6" />
    </spatial>
    <spatial name="BRA">
      <site site="BRA_P1" />
      <geom geom="TRI" sidesite="BRA_TRI_side" />
      <site site="BRA_P2" />
    </spatial>
    <spatial name="BRD">
      <site site="BRD_P1" />
      <site site="BRD_P2" />
      <site site="BRD_P3" />
    </spatial>
    <spatial name="TRIlong">
      <site site="TRIlong_P1" />
      <geom geom="TRI" sidesite="TRIlong_TRI_side" />
      <site site="TRIlong_P2" />
      <geom geom="TRI" sidesite="TRIlong_TRI_side" />
      <site site="TRIlong_P3" />
      <geom geom="TRI" sidesite="TRIlong_TRI_side" />
      <site site="TRIlong_P4" />
      <geom geom="TRI" sidesite="TRIlong_TRI_side" />
      <site site="TRIlong_P5" />
    </spatial>
    <spatial name="TRIlat">
      <site site="TRIlat_P1" />
      <geom geom="TRI" sidesite="TRIlat_TRI_side" />
      <site site="TRIlat_P2" />
      <geom geom="TRI" sidesite="TRIlat_TRI_side" />
      <site site="TRIlat_P3" />
      <geom geom="TRI" sidesite="TRIlat_TRI_side" />
      <site site="TRIlat_P4" />
      <geom geom="TRI" sidesite="TRIlat_TRI_side" />
      <site site="TRIlat_P5" />
    </spatial>
    <spatial name="TRImed">
      <site site="TRImed_P1" />
      <geom geom="TRI" sidesite="TRImed_TRI_side" />
      <site site="TRImed_P2" />
      <geom geom="TRI" sidesite="TRImed_TRI_side" />
      <site site="TRImed_P3" />
      <geom geom="TRI" sidesite="TRImed_TRI_side" />
      <site site="TRImed_P4" />
      <geom geom="TRI" sidesite="TRImed_TRI_side" />
      <site site="TRImed_P5" />
    </spatial>
  </tendon>
  <actuator>
    <muscle name="biceps_brevis" tendon="biceps_brevis" force="435.56" range="0.75 1.05" lengthrange="0.2839113802950025 0.32252625116961753" vmax="10.0" />
    <muscle name="BIClong" tendon="BIClong" force="624.3" range="0.75 1.05" lengthrange="0.35011819567338043 0.38396238580586817" vmax="10.0" />
    <muscle name="BICshort" tendon="BICshort" force="435.56" range="0.75 1.05" lengthrange="0.28410691154864925 0.322748376686952" vmax="10.0" />
    <muscle name="BRA" tendon="BRA" force="987.26" range="0.75 1.05" lengthrange="0.11491033728359781 0.14000827603353255" vmax="10.0" />
    <muscle name="BRD" tendon="BRD" force="276.0" range="0.75 1.05" lengthrange="0.25590341977157616 0.30639181404009286" vmax="10.0" />
    <muscle name="TRIlong" tendon="TRIlong" force="798.52" range="0.75 1.05" lengthrange="0.2374261105520243 0.27662335755075684" vmax="10.0" />
    <muscle name="TRIlat" tendon="TRIlat" force="624.3" range="0.75 1.05" lengthrange="0.17877649843824914 0.2120649067103071" vmax="10.0" />
    <muscle name="TRImed" tendon="TRImed" force="624.3" range="0.75 1.05" lengthrange="0.17175609599071495 0.20504450426277288" vmax="10.0" />
  </actuator>
</mujoco>
