<mujoco model="default_city">
  <compiler angle="radian"/>

  <asset>
    <material name="asphalt" rgba="0.22 0.23 0.25 1"/>
    <material name="sidewalk" rgba="0.62 0.62 0.6 1"/>
    <material name="paving" rgba="0.7 0.66 0.58 1"/>
    <material name="grass" rgba="0.3 0.55 0.25 1"/>
    <material name="gravel" rgba="0.66 0.6 0.48 1"/>
    <material name="concrete" rgba="0.55 0.55 0.55 1"/>
    <material name="stone" rgba="0.5 0.47 0.43 1"/>
    <material name="metal" rgba="0.3 0.3 0.32 1"/>
    <material name="wood" rgba="0.5 0.35 0.2 1"/>
    <material name="foliage" rgba="0.2 0.45 0.2 1"/>
    <material name="water" rgba="0.3 0.5 0.75 1"/>
    <material name="facade0" rgba="0.82 0.76 0.65 1"/>
    <material name="facade1" rgba="0.7 0.72 0.75 1"/>
    <material name="facade2" rgba="0.78 0.62 0.52 1"/>
    <material name="facade3" rgba="0.9 0.88 0.82 1"/>
    <material name="facade4" rgba="0.6 0.55 0.5 1"/>
  </asset>

  <worldbody>
    <geom name="ground" size="110 80 0.15" pos="0 0 -0.15" type="box" priority="1" friction="0.9 0.02 0.002" material="asphalt"/>
    <geom name="block_0_0" size="22.5 21.5 0.125" pos="-82.5 -53.5 0.025" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_3" size="0.08 2.5" pos="-97.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_4" size="0.08 2.5" pos="-97.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_5" size="0.08 2.5" pos="-82.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_6" size="0.08 2.5" pos="-82.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_7" size="0.08 2.5" pos="-67.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_8" size="0.08 2.5" pos="-67.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_9" size="0.08 2.5" pos="-104.4 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_10" size="0.08 2.5" pos="-60.6 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_11" size="0.08 2.5" pos="-104.4 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_12" size="0.08 2.5" pos="-60.6 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_13" size="0.08 2.5" pos="-104.4 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_14" size="0.08 2.5" pos="-60.6 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade4_15" size="17.3 5.83333 10.8676" pos="-82.5 -65.1667 10.9176" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="facade1_16" size="18.5 5.83333 7.30125" pos="-82.5 -53.5 7.35125" type="box" priority="1" friction="0.8 0.02 0.002" material="facade1"/>
    <geom name="facade2_17" size="17.3 5.83333 5.08949" pos="-82.5 -41.8333 5.13949" type="box" priority="1" friction="0.8 0.02 0.002" material="facade2"/>
    <geom name="block_1_0" size="22.5 21.5 0.125" pos="-27.5 -53.5 0.025" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_19" size="0.08 2.5" pos="-42.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_20" size="0.08 2.5" pos="-42.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_21" size="0.08 2.5" pos="-27.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_22" size="0.08 2.5" pos="-27.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_23" size="0.08 2.5" pos="-12.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_24" size="0.08 2.5" pos="-12.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_25" size="0.08 2.5" pos="-49.4 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_26" size="0.08 2.5" pos="-5.6 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_27" size="0.08 2.5" pos="-49.4 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_28" size="0.08 2.5" pos="-5.6 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_29" size="0.08 2.5" pos="-49.4 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_30" size="0.08 2.5" pos="-5.6 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade4_31" size="9.25 11.8 8.55951" pos="-36.75 -58 8.60951" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="facade3_32" size="9.25 13 7.13819" pos="-18.25 -58 7.18819" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="podium" size="12.5 2.5 0.45" pos="-27.5 -42.5 0.55" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step0" size="0.15 1.5 0.135" pos="-30 -38.65 0.185" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step1" size="0.15 1.5 0.22" pos="-30 -38.95 0.27" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step2" size="0.15 1.5 0.305" pos="-30 -39.25 0.355" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step3" size="0.15 1.5 0.39" pos="-30 -39.55 0.44" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step4" size="0.15 1.5 0.475" pos="-30 -39.85 0.525" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_ramp" size="1.37533 1.5 0.15" pos="-22.5 -38.7383 0.432342" quat="0.698401 -0.110616 -0.110616 -0.698401" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="block_2_0" size="22.5 21.5 0.09" pos="27.5 -53.5 -0.01" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_41" size="0.08 2.5" pos="12.5 -74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_42" size="0.08 2.5" pos="12.5 -32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_43" size="0.08 2.5" pos="27.5 -74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_44" size="0.08 2.5" pos="27.5 -32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_45" size="0.08 2.5" pos="42.5 -74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_46" size="0.08 2.5" pos="42.5 -32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_47" size="0.08 2.5" pos="5.6 -67.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_48" size="0.08 2.5" pos="49.4 -67.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_49" size="0.08 2.5" pos="5.6 -52.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_50" size="0.08 2.5" pos="49.4 -52.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_51" size="0.08 2.5" pos="5.6 -37.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_52" size="0.08 2.5" pos="49.4 -37.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade3_53" size="15 8.125 7.05" pos="27.5 -44.125 7.03" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="facade3_54" size="15 8.125 7.05" pos="27.5 -62.875 7.03" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="arcade_roof" size="15 1.25 0.2" pos="27.5 -53.5 4.28" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="block_3_0" size="22.5 21.5 0.125" pos="82.5 -53.5 0.025" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_57" size="0.08 2.5" pos="67.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_58" size="0.08 2.5" pos="67.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_59" size="0.08 2.5" pos="82.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_60" size="0.08 2.5" pos="82.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_61" size="0.08 2.5" pos="97.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_62" size="0.08 2.5" pos="97.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_63" size="0.08 2.5" pos="60.6 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_64" size="0.08 2.5" pos="104.4 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_65" size="0.08 2.5" pos="60.6 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_66" size="0.08 2.5" pos="104.4 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_67" size="0.08 2.5" pos="60.6 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_68" size="0.08 2.5" pos="104.4 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade2_69" size="9.25 16.9 9.20123" pos="73.25 -53.5 9.25123" type="box" priority="1" friction="0.8 0.02 0.002" material="facade2"/>
    <geom name="facade3_70" size="9.25 16.3 10.995" pos="91.75 -53.5 11.045" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="block_0_1" size="22.5 22 0.11" pos="-82.5 0 0.01" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_72" size="0.08 2.5" pos="-97.5 -21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_73" size="0.08 2.5" pos="-97.5 21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_74" size="0.08 2.5" pos="-82.5 -21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_75" size="0.08 2.5" pos="-82.5 21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_76" size="0.08 2.5" pos="-67.5 -21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_77" size="0.08 2.5" pos="-67.5 21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_78" size="0.08 2.5" pos="-104.4 -14.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_79" size="0.08 2.5" pos="-60.6 -14.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_80" size="0.08 2.5" pos="-104.4 0.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_81" size="0.08 2.5" pos="-60.6 0.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_82" size="0.08 2.5" pos="-104.4 15.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_83" size="0.08 2.5" pos="-60.6 15.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade4_84" size="9.25 16.8 6.66482" pos="-91.75 0 6.68482" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="facade0_85" size="9.25 18 9.64405" pos="-73.25 0 9.66405" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="gate_wall_w" size="0.8075 0.1 1" pos="-63.1925 10 1.12" type="box" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="gate_wall_e" size="0.8075 0.1 1" pos="-60.8075 10 1.12" type="box" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="plaza" size="22.5 22 0.1" pos="-27.5 0 0" type="box" priority="1" friction="0.8 0.02 0.002" material="paving"/>
    <geom name="metal_89" size="0.08 2.5" pos="-42.5 -21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_90" size="0.08 2.5" pos="-42.5 21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_91" size="0.08 2.5" pos="-27.5 -21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_92" size="0.08 2.5" pos="-27.5 21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_93" size="0.08 2.5" pos="-12.5 -21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_94" size="0.08 2.5" pos="-12.5 21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_95" size="0.08 2.5" pos="-49.4 -14.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_96" size="0.08 2.5" pos="-5.6 -14.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_97" size="0.08 2.5" pos="-49.4 0.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_98" size="0.08 2.5" pos="-5.6 0.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_99" size="0.08 2.5" pos="-49.4 15.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_100" size="0.08 2.5" pos="-5.6 15.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="fountain" size="3 0.3" pos="-27.5 0 0.4" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="water_102" size="2.7 0.025" pos="-27.5 0 0.725" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="water"/>
    <geom name="plaza_grass" size="5 5 0.035" pos="-41 13 0.085" type="box" priority="1" friction="0.45 0.02 0.004" material="grass"/>
    <geom name="plaza_gravel" size="5 5 0.04" pos="-14 -13 0.09" type="box" priority="1" friction="0.55 0.02 0.004" material="gravel"/>
    <geom name="wood_105" size="0.9 0.25 0.225" pos="-34 10.5 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="wood_106" size="0.9 0.25 0.225" pos="-21 10 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="wood_107" size="0.9 0.25 0.225" pos="-34 -10.5 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="wood_108" size="0.9 0.25 0.225" pos="-22 -15 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="concrete_109" size="0.6 0.6 0.3" pos="-44 -16 0.4" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="foliage_110" size="0.5" pos="-44 -16 1" material="foliage"/>
    <geom name="concrete_111" size="0.6 0.6 0.3" pos="-11 16 0.4" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="foliage_112" size="0.5" pos="-11 16 1" material="foliage"/>
    <geom name="concrete_113" size="0.6 0.6 0.3" pos="-44 -2 0.4" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="foliage_114" size="0.5" pos="-44 -2 1" material="foliage"/>
    <geom name="metal_115" size="0.1 0.45" pos="-40 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_116" size="0.1 0.45" pos="-38.5 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_117" size="0.1 0.45" pos="-37 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_118" size="0.1 0.45" pos="-35.5 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_119" size="0.1 0.45" pos="-34 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_120" size="0.1 0.45" pos="-32.5 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_121" size="0.1 0.45" pos="-31 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_122" size="0.15 1.5" pos="-44 6 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_123" size="1.5" pos="-44 6 4.1" material="foliage"/>
    <geom name="wood_124" size="0.15 1.5" pos="-11 -4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_125" size="1.5" pos="-11 -4 4.1" material="foliage"/>
    <geom name="block_2_1" size="22.5 22 0.08" pos="27.5 0 -0.02" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_127" size="0.08 2.5" pos="12.5 -21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_128" size="0.08 2.5" pos="12.5 21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_129" size="0.08 2.5" pos="27.5 -21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_130" size="0.08 2.5" pos="27.5 21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_131" size="0.08 2.5" pos="42.5 -21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_132" size="0.08 2.5" pos="42.5 21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_133" size="0.08 2.5" pos="5.6 -14.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_134" size="0.08 2.5" pos="49.4 -14.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_135" size="0.08 2.5" pos="5.6 0.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_136" size="0.08 2.5" pos="49.4 0.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_137" size="0.08 2.5" pos="5.6 15.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_138" size="0.08 2.5" pos="49.4 15.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade4_139" size="8 9 8.91167" pos="38 -9 8.87167" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="facade4_140" size="7.4 9 11.9288" pos="38 9 11.8888" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="terrace" size="7 12 0.525" pos="21 0 0.535" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step0" size="0.15 1.5 0.133333" pos="12.35 -4.5 0.0933333" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step1" size="0.15 1.5 0.216667" pos="12.65 -4.5 0.176667" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step2" size="0.15 1.5 0.3" pos="12.95 -4.5 0.26" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step3" size="0.15 1.5 0.383333" pos="13.25 -4.5 0.343333" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step4" size="0.15 1.5 0.466667" pos="13.55 -4.5 0.426667" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step5" size="0.15 1.5 0.55" pos="13.85 -4.5 0.51" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_ramp" size="1.93185 1.5 0.15" pos="12.1728 3.5 0.415111" quat="0.991445 0 -0.130526 0" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="block_3_1" size="22.5 22 0.11" pos="82.5 0 0.01" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_150" size="0.08 2.5" pos="67.5 -21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_151" size="0.08 2.5" pos="67.5 21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_152" size="0.08 2.5" pos="82.5 -21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_153" size="0.08 2.5" pos="82.5 21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_154" size="0.08 2.5" pos="97.5 -21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_155" size="0.08 2.5" pos="97.5 21.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_156" size="0.08 2.5" pos="60.6 -14.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_157" size="0.08 2.5" pos="104.4 -14.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_158" size="0.08 2.5" pos="60.6 0.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_159" size="0.08 2.5" pos="104.4 0.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_160" size="0.08 2.5" pos="60.6 15.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_161" size="0.08 2.5" pos="104.4 15.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="hill" size="10 10 0.625" pos="85 0 0.695" type="box" priority="1" friction="0.45 0.02 0.004" material="grass"/>
    <geom name="hill_10deg" size="3.45526 1.5 0.15" pos="71.6233 0 0.572279" quat="0.996195 0 -0.0871557 0" type="box" priority="1" friction="0.45 0.02 0.004" material="grass"/>
    <geom name="hill_20deg" size="1.75428 1.5 0.15" pos="96.5972 0 0.579046" quat="0 0.173648 0 0.984808" type="box" priority="1" friction="0.45 0.02 0.004" material="grass"/>
    <geom name="wood_165" size="0.15 1.5" pos="85 6 2.82" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_166" size="1.6" pos="85 6 5.32" material="foliage"/>
    <geom name="wood_167" size="0.15 1.5" pos="85 -6 2.82" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_168" size="1.6" pos="85 -6 5.32" material="foliage"/>
    <geom name="block_0_2" size="22.5 21.5 0.1" pos="-82.5 53.5 0" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_170" size="0.08 2.5" pos="-97.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_171" size="0.08 2.5" pos="-97.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_172" size="0.08 2.5" pos="-82.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_173" size="0.08 2.5" pos="-82.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_174" size="0.08 2.5" pos="-67.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_175" size="0.08 2.5" pos="-67.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_176" size="0.08 2.5" pos="-104.4 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_177" size="0.08 2.5" pos="-60.6 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_178" size="0.08 2.5" pos="-104.4 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_179" size="0.08 2.5" pos="-60.6 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_180" size="0.08 2.5" pos="-104.4 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_181" size="0.08 2.5" pos="-60.6 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade4_182" size="17.9 8.75 6.90636" pos="-82.5 44.75 6.90636" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="facade4_183" size="18.5 8.75 6.49302" pos="-82.5 62.25 6.49302" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="block_1_2" size="22.5 21.5 0.11" pos="-27.5 53.5 0.01" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_185" size="0.08 2.5" pos="-42.5 32.6 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_186" size="0.08 2.5" pos="-42.5 74.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_187" size="0.08 2.5" pos="-27.5 32.6 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_188" size="0.08 2.5" pos="-27.5 74.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_189" size="0.08 2.5" pos="-12.5 32.6 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_190" size="0.08 2.5" pos="-12.5 74.4 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_191" size="0.08 2.5" pos="-49.4 39.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_192" size="0.08 2.5" pos="-5.6 39.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_193" size="0.08 2.5" pos="-49.4 54.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_194" size="0.08 2.5" pos="-5.6 54.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_195" size="0.08 2.5" pos="-49.4 69.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_196" size="0.08 2.5" pos="-5.6 69.5 2.62" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade1_197" size="17.3 8.75 5.07801" pos="-27.5 44.75 5.09801" type="box" priority="1" friction="0.8 0.02 0.002" material="facade1"/>
    <geom name="facade4_198" size="17.9 8.75 6.20846" pos="-27.5 62.25 6.22846" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="block_2_2" size="22.5 21.5 0.1" pos="27.5 53.5 0" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_200" size="0.08 2.5" pos="12.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_201" size="0.08 2.5" pos="12.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_202" size="0.08 2.5" pos="27.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_203" size="0.08 2.5" pos="27.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_204" size="0.08 2.5" pos="42.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_205" size="0.08 2.5" pos="42.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_206" size="0.08 2.5" pos="5.6 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_207" size="0.08 2.5" pos="49.4 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_208" size="0.08 2.5" pos="5.6 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_209" size="0.08 2.5" pos="49.4 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_210" size="0.08 2.5" pos="5.6 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_211" size="0.08 2.5" pos="49.4 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade4_212" size="6.16667 16.3 8.87343" pos="15.1667 53.5 8.87343" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="facade0_213" size="6.16667 16.3 9.84788" pos="27.5 53.5 9.84788" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="facade1_214" size="6.16667 16.3 5.73622" pos="39.8333 53.5 5.73622" type="box" priority="1" friction="0.8 0.02 0.002" material="facade1"/>
    <geom name="block_3_2" size="22.5 21.5 0.1" pos="82.5 53.5 0" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_216" size="0.08 2.5" pos="67.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_217" size="0.08 2.5" pos="67.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_218" size="0.08 2.5" pos="82.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_219" size="0.08 2.5" pos="82.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_220" size="0.08 2.5" pos="97.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_221" size="0.08 2.5" pos="97.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_222" size="0.08 2.5" pos="60.6 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_223" size="0.08 2.5" pos="104.4 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_224" size="0.08 2.5" pos="60.6 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_225" size="0.08 2.5" pos="104.4 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_226" size="0.08 2.5" pos="60.6 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_227" size="0.08 2.5" pos="104.4 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="facade3_228" size="6.16667 9.9 11.585" pos="70.1667 60.5 11.585" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="facade0_229" size="6.16667 9.9 9.53638" pos="82.5 60.5 9.53638" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="facade2_230" size="6.16667 10.5 7.95724" pos="94.8333 60.5 7.95724" type="box" priority="1" friction="0.8 0.02 0.002" material="facade2"/>
    <geom name="yard" size="16.5 3.25 0.035" pos="82.5 40.25 0.085" type="box" priority="1" friction="0.55 0.02 0.004" material="gravel"/>
    <geom name="dock_50cm" size="7.5 3 0.275" pos="77.5 47 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="step_20cm" size="4 3 0.125" pos="92 47 0.175" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <light pos="0 0 80" dir="0.282216 0.188144 -0.940721" type="directional"/>
  </worldbody>
</mujoco>
