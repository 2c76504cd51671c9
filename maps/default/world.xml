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
    <material name="car0" rgba="0.7 0.1 0.1 1"/>
    <material name="car1" rgba="0.15 0.2 0.45 1"/>
    <material name="car2" rgba="0.85 0.85 0.85 1"/>
    <material name="car3" rgba="0.1 0.1 0.1 1"/>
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
    <geom name="wood_5" size="0.15 1.5" pos="-90 -74.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_6" size="1.2" pos="-90 -74.4 4.35" group="4" material="foliage"/>
    <geom name="wood_7" size="0.15 1.5" pos="-90 -32.6 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_8" size="1.2" pos="-90 -32.6 4.35" group="4" material="foliage"/>
    <geom name="metal_9" size="0.08 2.5" pos="-82.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_10" size="0.08 2.5" pos="-82.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_11" size="0.15 1.5" pos="-75 -74.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_12" size="1.2" pos="-75 -74.4 4.35" group="4" material="foliage"/>
    <geom name="wood_13" size="0.15 1.5" pos="-75 -32.6 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_14" size="1.2" pos="-75 -32.6 4.35" group="4" material="foliage"/>
    <geom name="metal_15" size="0.08 2.5" pos="-67.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_16" size="0.08 2.5" pos="-67.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car2_17" size="2.25 0.9 0.75" pos="-84.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car1_18" size="2.25 0.9 0.75" pos="-78 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_19" size="2.25 0.9 0.75" pos="-71.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_20" size="2.25 0.9 0.75" pos="-84.5 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car1_21" size="2.25 0.9 0.75" pos="-78 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_22" size="2.25 0.9 0.75" pos="-71.5 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="metal_23" size="0.08 2.5" pos="-104.4 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_24" size="0.08 2.5" pos="-60.6 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_25" size="0.15 1.5" pos="-104.4 -60 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_26" size="1.2" pos="-104.4 -60 4.35" group="4" material="foliage"/>
    <geom name="wood_27" size="0.15 1.5" pos="-60.6 -60 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_28" size="1.2" pos="-60.6 -60 4.35" group="4" material="foliage"/>
    <geom name="metal_29" size="0.08 2.5" pos="-104.4 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_30" size="0.08 2.5" pos="-60.6 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_31" size="0.15 1.5" pos="-104.4 -45 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_32" size="1.2" pos="-104.4 -45 4.35" group="4" material="foliage"/>
    <geom name="wood_33" size="0.15 1.5" pos="-60.6 -45 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_34" size="1.2" pos="-60.6 -45 4.35" group="4" material="foliage"/>
    <geom name="metal_35" size="0.08 2.5" pos="-104.4 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_36" size="0.08 2.5" pos="-60.6 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car1_37" size="0.9 2.25 0.75" pos="-106.2 -67.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car2_38" size="0.9 2.25 0.75" pos="-106.2 -61 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_39" size="0.9 2.25 0.75" pos="-58.8 -67.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_40" size="0.9 2.25 0.75" pos="-58.8 -61 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car2_41" size="0.9 2.25 0.75" pos="-58.8 -54.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car0_42" size="0.9 2.25 0.75" pos="-58.8 -48 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_43" size="0.9 2.25 0.75" pos="-58.8 -41.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="facade3_44" size="17.3 5.83333 8.90588" pos="-82.5 -65.1667 8.95588" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="facade2_45" size="18.5 5.83333 6.90636" pos="-82.5 -53.5 6.95636" type="box" priority="1" friction="0.8 0.02 0.002" material="facade2"/>
    <geom name="facade0_46" size="17.3 5.83333 6.49302" pos="-82.5 -41.8333 6.54302" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="block_1_0" size="22.5 21.5 0.125" pos="-27.5 -53.5 0.025" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_48" size="0.08 2.5" pos="-42.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_49" size="0.08 2.5" pos="-42.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_50" size="0.15 1.5" pos="-35 -74.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_51" size="1.2" pos="-35 -74.4 4.35" group="4" material="foliage"/>
    <geom name="wood_52" size="0.15 1.5" pos="-35 -32.6 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_53" size="1.2" pos="-35 -32.6 4.35" group="4" material="foliage"/>
    <geom name="metal_54" size="0.08 2.5" pos="-27.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_55" size="0.08 2.5" pos="-27.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_56" size="0.15 1.5" pos="-20 -74.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_57" size="1.2" pos="-20 -74.4 4.35" group="4" material="foliage"/>
    <geom name="wood_58" size="0.15 1.5" pos="-20 -32.6 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_59" size="1.2" pos="-20 -32.6 4.35" group="4" material="foliage"/>
    <geom name="metal_60" size="0.08 2.5" pos="-12.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_61" size="0.08 2.5" pos="-12.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car2_62" size="2.25 0.9 0.75" pos="-42.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car1_63" size="2.25 0.9 0.75" pos="-36 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car0_64" size="2.25 0.9 0.75" pos="-23 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car3_65" size="2.25 0.9 0.75" pos="-16.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_66" size="2.25 0.9 0.75" pos="-42.5 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car0_67" size="2.25 0.9 0.75" pos="-16.5 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="metal_68" size="0.08 2.5" pos="-49.4 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_69" size="0.08 2.5" pos="-5.6 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_70" size="0.15 1.5" pos="-49.4 -60 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_71" size="1.2" pos="-49.4 -60 4.35" group="4" material="foliage"/>
    <geom name="wood_72" size="0.15 1.5" pos="-5.6 -60 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_73" size="1.2" pos="-5.6 -60 4.35" group="4" material="foliage"/>
    <geom name="metal_74" size="0.08 2.5" pos="-49.4 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_75" size="0.08 2.5" pos="-5.6 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_76" size="0.15 1.5" pos="-49.4 -45 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_77" size="1.2" pos="-49.4 -45 4.35" group="4" material="foliage"/>
    <geom name="wood_78" size="0.15 1.5" pos="-5.6 -45 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_79" size="1.2" pos="-5.6 -45 4.35" group="4" material="foliage"/>
    <geom name="metal_80" size="0.08 2.5" pos="-49.4 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_81" size="0.08 2.5" pos="-5.6 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car2_82" size="0.9 2.25 0.75" pos="-51.2 -67.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_83" size="0.9 2.25 0.75" pos="-51.2 -54.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_84" size="0.9 2.25 0.75" pos="-51.2 -48 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_85" size="0.9 2.25 0.75" pos="-51.2 -41.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car1_86" size="0.9 2.25 0.75" pos="-3.8 -67.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car2_87" size="0.9 2.25 0.75" pos="-3.8 -54.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_88" size="0.9 2.25 0.75" pos="-3.8 -48 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="facade4_89" size="9.25 12.4 10.1234" pos="-36.75 -58 10.1734" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="facade1_90" size="9.25 13 8.35235" pos="-18.25 -58 8.40235" type="box" priority="1" friction="0.8 0.02 0.002" material="facade1"/>
    <geom name="podium" size="12.5 2.5 0.45" pos="-27.5 -42.5 0.55" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step0" size="0.15 1.5 0.135" pos="-30 -38.65 0.185" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step1" size="0.15 1.5 0.22" pos="-30 -38.95 0.27" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step2" size="0.15 1.5 0.305" pos="-30 -39.25 0.355" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step3" size="0.15 1.5 0.39" pos="-30 -39.55 0.44" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_stairs_step4" size="0.15 1.5 0.475" pos="-30 -39.85 0.525" quat="0.707107 0 0 -0.707107" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="podium_ramp" size="1.37533 1.5 0.15" pos="-22.5 -38.7383 0.432342" quat="0.698401 -0.110616 -0.110616 -0.698401" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="block_2_0" size="22.5 21.5 0.09" pos="27.5 -53.5 -0.01" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_99" size="0.08 2.5" pos="12.5 -74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_100" size="0.08 2.5" pos="12.5 -32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_101" size="0.15 1.5" pos="20 -74.4 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_102" size="1.2" pos="20 -74.4 4.28" group="4" material="foliage"/>
    <geom name="wood_103" size="0.15 1.5" pos="20 -32.6 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_104" size="1.2" pos="20 -32.6 4.28" group="4" material="foliage"/>
    <geom name="metal_105" size="0.08 2.5" pos="27.5 -74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_106" size="0.08 2.5" pos="27.5 -32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_107" size="0.15 1.5" pos="35 -74.4 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_108" size="1.2" pos="35 -74.4 4.28" group="4" material="foliage"/>
    <geom name="wood_109" size="0.15 1.5" pos="35 -32.6 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_110" size="1.2" pos="35 -32.6 4.28" group="4" material="foliage"/>
    <geom name="metal_111" size="0.08 2.5" pos="42.5 -74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_112" size="0.08 2.5" pos="42.5 -32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car3_113" size="2.25 0.9 0.75" pos="12.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car0_114" size="2.25 0.9 0.75" pos="25.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car1_115" size="2.25 0.9 0.75" pos="38.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_116" size="2.25 0.9 0.75" pos="19 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="metal_117" size="0.08 2.5" pos="5.6 -67.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_118" size="0.08 2.5" pos="49.4 -67.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_119" size="0.15 1.5" pos="5.6 -60 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_120" size="1.2" pos="5.6 -60 4.28" group="4" material="foliage"/>
    <geom name="wood_121" size="0.15 1.5" pos="49.4 -60 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_122" size="1.2" pos="49.4 -60 4.28" group="4" material="foliage"/>
    <geom name="metal_123" size="0.08 2.5" pos="5.6 -52.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_124" size="0.08 2.5" pos="49.4 -52.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_125" size="0.15 1.5" pos="5.6 -45 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_126" size="1.2" pos="5.6 -45 4.28" group="4" material="foliage"/>
    <geom name="wood_127" size="0.15 1.5" pos="49.4 -45 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_128" size="1.2" pos="49.4 -45 4.28" group="4" material="foliage"/>
    <geom name="metal_129" size="0.08 2.5" pos="5.6 -37.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_130" size="0.08 2.5" pos="49.4 -37.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car1_131" size="0.9 2.25 0.75" pos="3.8 -67.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car0_132" size="0.9 2.25 0.75" pos="3.8 -61 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_133" size="0.9 2.25 0.75" pos="3.8 -48 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_134" size="0.9 2.25 0.75" pos="51.2 -61 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car3_135" size="0.9 2.25 0.75" pos="51.2 -54.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car1_136" size="0.9 2.25 0.75" pos="51.2 -48 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_137" size="0.9 2.25 0.75" pos="51.2 -41.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="facade3_138" size="15 8.125 7.05" pos="27.5 -44.125 7.03" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="facade3_139" size="15 8.125 7.05" pos="27.5 -62.875 7.03" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="arcade_roof" size="15 1.25 0.2" pos="27.5 -53.5 4.28" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="block_3_0" size="22.5 21.5 0.125" pos="82.5 -53.5 0.025" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_142" size="0.08 2.5" pos="67.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_143" size="0.08 2.5" pos="67.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_144" size="0.15 1.5" pos="75 -74.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_145" size="1.2" pos="75 -74.4 4.35" group="4" material="foliage"/>
    <geom name="wood_146" size="0.15 1.5" pos="75 -32.6 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_147" size="1.2" pos="75 -32.6 4.35" group="4" material="foliage"/>
    <geom name="metal_148" size="0.08 2.5" pos="82.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_149" size="0.08 2.5" pos="82.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_150" size="0.15 1.5" pos="90 -74.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_151" size="1.2" pos="90 -74.4 4.35" group="4" material="foliage"/>
    <geom name="wood_152" size="0.15 1.5" pos="90 -32.6 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_153" size="1.2" pos="90 -32.6 4.35" group="4" material="foliage"/>
    <geom name="metal_154" size="0.08 2.5" pos="97.5 -74.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_155" size="0.08 2.5" pos="97.5 -32.6 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car3_156" size="2.25 0.9 0.75" pos="67.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car2_157" size="2.25 0.9 0.75" pos="74 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_158" size="2.25 0.9 0.75" pos="87 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car1_159" size="2.25 0.9 0.75" pos="93.5 -76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car1_160" size="2.25 0.9 0.75" pos="67.5 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_161" size="2.25 0.9 0.75" pos="80.5 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car1_162" size="2.25 0.9 0.75" pos="87 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_163" size="2.25 0.9 0.75" pos="93.5 -30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="metal_164" size="0.08 2.5" pos="60.6 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_165" size="0.08 2.5" pos="104.4 -67.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_166" size="0.15 1.5" pos="60.6 -60 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_167" size="1.2" pos="60.6 -60 4.35" group="4" material="foliage"/>
    <geom name="wood_168" size="0.15 1.5" pos="104.4 -60 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_169" size="1.2" pos="104.4 -60 4.35" group="4" material="foliage"/>
    <geom name="metal_170" size="0.08 2.5" pos="60.6 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_171" size="0.08 2.5" pos="104.4 -52.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_172" size="0.15 1.5" pos="60.6 -45 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_173" size="1.2" pos="60.6 -45 4.35" group="4" material="foliage"/>
    <geom name="wood_174" size="0.15 1.5" pos="104.4 -45 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_175" size="1.2" pos="104.4 -45 4.35" group="4" material="foliage"/>
    <geom name="metal_176" size="0.08 2.5" pos="60.6 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_177" size="0.08 2.5" pos="104.4 -37.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car1_178" size="0.9 2.25 0.75" pos="58.8 -67.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car2_179" size="0.9 2.25 0.75" pos="58.8 -61 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_180" size="0.9 2.25 0.75" pos="58.8 -54.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_181" size="0.9 2.25 0.75" pos="58.8 -41.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car2_182" size="0.9 2.25 0.75" pos="106.2 -61 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_183" size="0.9 2.25 0.75" pos="106.2 -48 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_184" size="0.9 2.25 0.75" pos="106.2 -41.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="facade2_185" size="18.5 5.83333 9.76346" pos="82.5 -65.1667 9.81346" type="box" priority="1" friction="0.8 0.02 0.002" material="facade2"/>
    <geom name="facade0_186" size="17.3 5.83333 8.89753" pos="82.5 -53.5 8.94753" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="facade0_187" size="17.3 5.83333 6.74818" pos="82.5 -41.8333 6.79818" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="block_0_1" size="22.5 22 0.08" pos="-82.5 0 -0.02" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_189" size="0.08 2.5" pos="-97.5 -21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_190" size="0.08 2.5" pos="-97.5 21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_191" size="0.15 1.5" pos="-90 -21.4 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_192" size="1.2" pos="-90 -21.4 4.26" group="4" material="foliage"/>
    <geom name="wood_193" size="0.15 1.5" pos="-90 21.4 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_194" size="1.2" pos="-90 21.4 4.26" group="4" material="foliage"/>
    <geom name="metal_195" size="0.08 2.5" pos="-82.5 -21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_196" size="0.08 2.5" pos="-82.5 21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_197" size="0.15 1.5" pos="-75 -21.4 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_198" size="1.2" pos="-75 -21.4 4.26" group="4" material="foliage"/>
    <geom name="wood_199" size="0.15 1.5" pos="-75 21.4 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_200" size="1.2" pos="-75 21.4 4.26" group="4" material="foliage"/>
    <geom name="metal_201" size="0.08 2.5" pos="-67.5 -21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_202" size="0.08 2.5" pos="-67.5 21.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car0_203" size="2.25 0.9 0.75" pos="-97.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_204" size="2.25 0.9 0.75" pos="-91 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car3_205" size="2.25 0.9 0.75" pos="-78 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car1_206" size="2.25 0.9 0.75" pos="-71.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car0_207" size="2.25 0.9 0.75" pos="-91 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car3_208" size="2.25 0.9 0.75" pos="-84.5 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_209" size="2.25 0.9 0.75" pos="-78 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="metal_210" size="0.08 2.5" pos="-104.4 -14.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_211" size="0.08 2.5" pos="-60.6 -14.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_212" size="0.15 1.5" pos="-104.4 -7 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_213" size="1.2" pos="-104.4 -7 4.26" group="4" material="foliage"/>
    <geom name="wood_214" size="0.15 1.5" pos="-60.6 -7 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_215" size="1.2" pos="-60.6 -7 4.26" group="4" material="foliage"/>
    <geom name="metal_216" size="0.08 2.5" pos="-104.4 0.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_217" size="0.08 2.5" pos="-60.6 0.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_218" size="0.15 1.5" pos="-104.4 8 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_219" size="1.2" pos="-104.4 8 4.26" group="4" material="foliage"/>
    <geom name="wood_220" size="0.15 1.5" pos="-60.6 8 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_221" size="1.2" pos="-60.6 8 4.26" group="4" material="foliage"/>
    <geom name="metal_222" size="0.08 2.5" pos="-104.4 15.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_223" size="0.08 2.5" pos="-60.6 15.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car3_224" size="0.9 2.25 0.75" pos="-106.2 -14.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_225" size="0.9 2.25 0.75" pos="-106.2 -8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_226" size="0.9 2.25 0.75" pos="-106.2 -1.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car0_227" size="0.9 2.25 0.75" pos="-106.2 11.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car1_228" size="0.9 2.25 0.75" pos="-58.8 -14.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_229" size="0.9 2.25 0.75" pos="-58.8 -1.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="facade3_230" size="6.16667 18 12.3367" pos="-94.8333 0 12.2967" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="facade1_231" size="6.16667 18 8.03707" pos="-82.5 0 7.99707" type="box" priority="1" friction="0.8 0.02 0.002" material="facade1"/>
    <geom name="facade1_232" size="6.16667 16.8 5.43028" pos="-70.1667 0 5.39028" type="box" priority="1" friction="0.8 0.02 0.002" material="facade1"/>
    <geom name="gate_wall_w" size="0.8075 0.1 1" pos="-63.1925 10 1.06" type="box" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="gate_wall_e" size="0.8075 0.1 1" pos="-60.8075 10 1.06" type="box" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="plaza" size="22.5 22 0.1" pos="-27.5 0 0" type="box" priority="1" friction="0.8 0.02 0.002" material="paving"/>
    <geom name="metal_236" size="0.08 2.5" pos="-42.5 -21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_237" size="0.08 2.5" pos="-42.5 21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_238" size="0.15 1.5" pos="-35 -21.4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_239" size="1.2" pos="-35 -21.4 4.3" group="4" material="foliage"/>
    <geom name="wood_240" size="0.15 1.5" pos="-35 21.4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_241" size="1.2" pos="-35 21.4 4.3" group="4" material="foliage"/>
    <geom name="metal_242" size="0.08 2.5" pos="-27.5 -21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_243" size="0.08 2.5" pos="-27.5 21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_244" size="0.15 1.5" pos="-20 -21.4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_245" size="1.2" pos="-20 -21.4 4.3" group="4" material="foliage"/>
    <geom name="wood_246" size="0.15 1.5" pos="-20 21.4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_247" size="1.2" pos="-20 21.4 4.3" group="4" material="foliage"/>
    <geom name="metal_248" size="0.08 2.5" pos="-12.5 -21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_249" size="0.08 2.5" pos="-12.5 21.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car1_250" size="2.25 0.9 0.75" pos="-42.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_251" size="2.25 0.9 0.75" pos="-29.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car0_252" size="2.25 0.9 0.75" pos="-16.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_253" size="2.25 0.9 0.75" pos="-36 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car0_254" size="2.25 0.9 0.75" pos="-23 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="metal_255" size="0.08 2.5" pos="-49.4 -14.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_256" size="0.08 2.5" pos="-5.6 -14.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_257" size="0.15 1.5" pos="-49.4 -7 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_258" size="1.2" pos="-49.4 -7 4.3" group="4" material="foliage"/>
    <geom name="wood_259" size="0.15 1.5" pos="-5.6 -7 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_260" size="1.2" pos="-5.6 -7 4.3" group="4" material="foliage"/>
    <geom name="metal_261" size="0.08 2.5" pos="-49.4 0.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_262" size="0.08 2.5" pos="-5.6 0.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_263" size="0.15 1.5" pos="-49.4 8 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_264" size="1.2" pos="-49.4 8 4.3" group="4" material="foliage"/>
    <geom name="wood_265" size="0.15 1.5" pos="-5.6 8 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_266" size="1.2" pos="-5.6 8 4.3" group="4" material="foliage"/>
    <geom name="metal_267" size="0.08 2.5" pos="-49.4 15.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_268" size="0.08 2.5" pos="-5.6 15.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car2_269" size="0.9 2.25 0.75" pos="-51.2 -14.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_270" size="0.9 2.25 0.75" pos="-51.2 -8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car1_271" size="0.9 2.25 0.75" pos="-3.8 -14.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_272" size="0.9 2.25 0.75" pos="-3.8 11.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="fountain" size="3 0.3" pos="-27.5 0 0.4" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="water_274" size="2.7 0.025" pos="-27.5 0 0.725" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="water"/>
    <geom name="plaza_grass" size="5 5 0.035" pos="-41 13 0.085" type="box" priority="1" friction="0.45 0.02 0.004" material="grass"/>
    <geom name="plaza_gravel" size="5 5 0.04" pos="-14 -13 0.09" type="box" priority="1" friction="0.55 0.02 0.004" material="gravel"/>
    <geom name="wood_277" size="0.9 0.25 0.225" pos="-34 10.5 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="wood_278" size="0.9 0.25 0.225" pos="-21 10 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="wood_279" size="0.9 0.25 0.225" pos="-34 -10.5 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="wood_280" size="0.9 0.25 0.225" pos="-22 -15 0.325" type="box" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="concrete_281" size="0.6 0.6 0.3" pos="-44 -16 0.4" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="foliage_282" size="0.5" pos="-44 -16 1" material="foliage"/>
    <geom name="concrete_283" size="0.6 0.6 0.3" pos="-11 16 0.4" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="foliage_284" size="0.5" pos="-11 16 1" material="foliage"/>
    <geom name="concrete_285" size="0.6 0.6 0.3" pos="-44 -2 0.4" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="foliage_286" size="0.5" pos="-44 -2 1" material="foliage"/>
    <geom name="metal_287" size="0.1 0.45" pos="-40 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_288" size="0.1 0.45" pos="-38.5 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_289" size="0.1 0.45" pos="-37 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_290" size="0.1 0.45" pos="-35.5 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_291" size="0.1 0.45" pos="-34 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_292" size="0.1 0.45" pos="-32.5 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_293" size="0.1 0.45" pos="-31 -21.2 0.55" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_294" size="0.15 1.5" pos="-44 6 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_295" size="1.5" pos="-44 6 4.1" group="4" material="foliage"/>
    <geom name="wood_296" size="0.15 1.5" pos="-11 -4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_297" size="1.5" pos="-11 -4 4.1" group="4" material="foliage"/>
    <geom name="block_2_1" size="22.5 22 0.125" pos="27.5 0 0.025" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_299" size="0.08 2.5" pos="12.5 -21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_300" size="0.08 2.5" pos="12.5 21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_301" size="0.15 1.5" pos="20 -21.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_302" size="1.2" pos="20 -21.4 4.35" group="4" material="foliage"/>
    <geom name="wood_303" size="0.15 1.5" pos="20 21.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_304" size="1.2" pos="20 21.4 4.35" group="4" material="foliage"/>
    <geom name="metal_305" size="0.08 2.5" pos="27.5 -21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_306" size="0.08 2.5" pos="27.5 21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_307" size="0.15 1.5" pos="35 -21.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_308" size="1.2" pos="35 -21.4 4.35" group="4" material="foliage"/>
    <geom name="wood_309" size="0.15 1.5" pos="35 21.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_310" size="1.2" pos="35 21.4 4.35" group="4" material="foliage"/>
    <geom name="metal_311" size="0.08 2.5" pos="42.5 -21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_312" size="0.08 2.5" pos="42.5 21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car0_313" size="2.25 0.9 0.75" pos="12.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_314" size="2.25 0.9 0.75" pos="19 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_315" size="2.25 0.9 0.75" pos="25.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car0_316" size="2.25 0.9 0.75" pos="32 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_317" size="2.25 0.9 0.75" pos="38.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_318" size="2.25 0.9 0.75" pos="12.5 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_319" size="2.25 0.9 0.75" pos="19 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_320" size="2.25 0.9 0.75" pos="25.5 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_321" size="2.25 0.9 0.75" pos="32 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_322" size="2.25 0.9 0.75" pos="38.5 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="metal_323" size="0.08 2.5" pos="5.6 -14.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_324" size="0.08 2.5" pos="49.4 -14.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_325" size="0.15 1.5" pos="5.6 -7 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_326" size="1.2" pos="5.6 -7 4.35" group="4" material="foliage"/>
    <geom name="wood_327" size="0.15 1.5" pos="49.4 -7 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_328" size="1.2" pos="49.4 -7 4.35" group="4" material="foliage"/>
    <geom name="metal_329" size="0.08 2.5" pos="5.6 0.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_330" size="0.08 2.5" pos="49.4 0.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_331" size="0.15 1.5" pos="5.6 8 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_332" size="1.2" pos="5.6 8 4.35" group="4" material="foliage"/>
    <geom name="wood_333" size="0.15 1.5" pos="49.4 8 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_334" size="1.2" pos="49.4 8 4.35" group="4" material="foliage"/>
    <geom name="metal_335" size="0.08 2.5" pos="5.6 15.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_336" size="0.08 2.5" pos="49.4 15.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car3_337" size="0.9 2.25 0.75" pos="3.8 5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car2_338" size="0.9 2.25 0.75" pos="3.8 11.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_339" size="0.9 2.25 0.75" pos="51.2 5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car1_340" size="0.9 2.25 0.75" pos="51.2 11.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="facade0_341" size="8 9 9.74959" pos="38 -9 9.79959" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="facade3_342" size="6.8 9 7.40291" pos="38 9 7.45291" type="box" priority="1" friction="0.8 0.02 0.002" material="facade3"/>
    <geom name="terrace" size="7 12 0.525" pos="21 0 0.625" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step0" size="0.15 1.5 0.133333" pos="12.35 -4.5 0.183333" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step1" size="0.15 1.5 0.216667" pos="12.65 -4.5 0.266667" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step2" size="0.15 1.5 0.3" pos="12.95 -4.5 0.35" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step3" size="0.15 1.5 0.383333" pos="13.25 -4.5 0.433333" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step4" size="0.15 1.5 0.466667" pos="13.55 -4.5 0.516667" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_stairs_step5" size="0.15 1.5 0.55" pos="13.85 -4.5 0.6" type="box" priority="1" friction="0.8 0.02 0.002" material="stone"/>
    <geom name="terrace_ramp" size="1.93185 1.5 0.15" pos="12.1728 3.5 0.505111" quat="0.991445 0 -0.130526 0" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="block_3_1" size="22.5 22 0.125" pos="82.5 0 0.025" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_352" size="0.08 2.5" pos="67.5 -21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_353" size="0.08 2.5" pos="67.5 21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_354" size="0.15 1.5" pos="75 -21.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_355" size="1.2" pos="75 -21.4 4.35" group="4" material="foliage"/>
    <geom name="wood_356" size="0.15 1.5" pos="75 21.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_357" size="1.2" pos="75 21.4 4.35" group="4" material="foliage"/>
    <geom name="metal_358" size="0.08 2.5" pos="82.5 -21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_359" size="0.08 2.5" pos="82.5 21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_360" size="0.15 1.5" pos="90 -21.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_361" size="1.2" pos="90 -21.4 4.35" group="4" material="foliage"/>
    <geom name="wood_362" size="0.15 1.5" pos="90 21.4 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_363" size="1.2" pos="90 21.4 4.35" group="4" material="foliage"/>
    <geom name="metal_364" size="0.08 2.5" pos="97.5 -21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_365" size="0.08 2.5" pos="97.5 21.4 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car3_366" size="2.25 0.9 0.75" pos="74 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_367" size="2.25 0.9 0.75" pos="87 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car1_368" size="2.25 0.9 0.75" pos="93.5 -23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car2_369" size="2.25 0.9 0.75" pos="74 23.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="metal_370" size="0.08 2.5" pos="60.6 -14.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_371" size="0.08 2.5" pos="104.4 -14.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_372" size="0.15 1.5" pos="60.6 -7 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_373" size="1.2" pos="60.6 -7 4.35" group="4" material="foliage"/>
    <geom name="wood_374" size="0.15 1.5" pos="104.4 -7 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_375" size="1.2" pos="104.4 -7 4.35" group="4" material="foliage"/>
    <geom name="metal_376" size="0.08 2.5" pos="60.6 0.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_377" size="0.08 2.5" pos="104.4 0.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_378" size="0.15 1.5" pos="60.6 8 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_379" size="1.2" pos="60.6 8 4.35" group="4" material="foliage"/>
    <geom name="wood_380" size="0.15 1.5" pos="104.4 8 1.65" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_381" size="1.2" pos="104.4 8 4.35" group="4" material="foliage"/>
    <geom name="metal_382" size="0.08 2.5" pos="60.6 15.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_383" size="0.08 2.5" pos="104.4 15.5 2.65" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car0_384" size="0.9 2.25 0.75" pos="58.8 -8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_385" size="0.9 2.25 0.75" pos="58.8 11.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car1_386" size="0.9 2.25 0.75" pos="106.2 -14.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car2_387" size="0.9 2.25 0.75" pos="106.2 -8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_388" size="0.9 2.25 0.75" pos="106.2 -1.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_389" size="0.9 2.25 0.75" pos="106.2 5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_390" size="0.9 2.25 0.75" pos="106.2 11.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="hill" size="10 10 0.625" pos="85 0 0.725" type="box" priority="1" friction="0.45 0.02 0.004" material="grass"/>
    <geom name="hill_10deg" size="3.45526 1.5 0.15" pos="71.6233 0 0.602279" quat="0.996195 0 -0.0871557 0" type="box" priority="1" friction="0.45 0.02 0.004" material="grass"/>
    <geom name="hill_20deg" size="1.75428 1.5 0.15" pos="96.5972 0 0.609046" quat="0 0.173648 0 0.984808" type="box" priority="1" friction="0.45 0.02 0.004" material="grass"/>
    <geom name="wood_394" size="0.15 1.5" pos="85 6 2.85" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_395" size="1.6" pos="85 6 5.35" group="4" material="foliage"/>
    <geom name="wood_396" size="0.15 1.5" pos="85 -6 2.85" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_397" size="1.6" pos="85 -6 5.35" group="4" material="foliage"/>
    <geom name="block_0_2" size="22.5 21.5 0.1" pos="-82.5 53.5 0" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_399" size="0.08 2.5" pos="-97.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_400" size="0.08 2.5" pos="-97.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_401" size="0.15 1.5" pos="-90 32.6 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_402" size="1.2" pos="-90 32.6 4.3" group="4" material="foliage"/>
    <geom name="wood_403" size="0.15 1.5" pos="-90 74.4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_404" size="1.2" pos="-90 74.4 4.3" group="4" material="foliage"/>
    <geom name="metal_405" size="0.08 2.5" pos="-82.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_406" size="0.08 2.5" pos="-82.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_407" size="0.15 1.5" pos="-75 32.6 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_408" size="1.2" pos="-75 32.6 4.3" group="4" material="foliage"/>
    <geom name="wood_409" size="0.15 1.5" pos="-75 74.4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_410" size="1.2" pos="-75 74.4 4.3" group="4" material="foliage"/>
    <geom name="metal_411" size="0.08 2.5" pos="-67.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_412" size="0.08 2.5" pos="-67.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car2_413" size="2.25 0.9 0.75" pos="-91 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car1_414" size="2.25 0.9 0.75" pos="-84.5 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car1_415" size="2.25 0.9 0.75" pos="-97.5 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car1_416" size="2.25 0.9 0.75" pos="-91 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car2_417" size="2.25 0.9 0.75" pos="-84.5 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car0_418" size="2.25 0.9 0.75" pos="-78 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_419" size="2.25 0.9 0.75" pos="-71.5 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="metal_420" size="0.08 2.5" pos="-104.4 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_421" size="0.08 2.5" pos="-60.6 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_422" size="0.15 1.5" pos="-104.4 47 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_423" size="1.2" pos="-104.4 47 4.3" group="4" material="foliage"/>
    <geom name="wood_424" size="0.15 1.5" pos="-60.6 47 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_425" size="1.2" pos="-60.6 47 4.3" group="4" material="foliage"/>
    <geom name="metal_426" size="0.08 2.5" pos="-104.4 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_427" size="0.08 2.5" pos="-60.6 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_428" size="0.15 1.5" pos="-104.4 62 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_429" size="1.2" pos="-104.4 62 4.3" group="4" material="foliage"/>
    <geom name="wood_430" size="0.15 1.5" pos="-60.6 62 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_431" size="1.2" pos="-60.6 62 4.3" group="4" material="foliage"/>
    <geom name="metal_432" size="0.08 2.5" pos="-104.4 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_433" size="0.08 2.5" pos="-60.6 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car0_434" size="0.9 2.25 0.75" pos="-106.2 46 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_435" size="0.9 2.25 0.75" pos="-106.2 52.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car0_436" size="0.9 2.25 0.75" pos="-106.2 65.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car3_437" size="0.9 2.25 0.75" pos="-58.8 39.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car0_438" size="0.9 2.25 0.75" pos="-58.8 46 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car3_439" size="0.9 2.25 0.75" pos="-58.8 59 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="facade0_440" size="9.25 16.9 6.45358" pos="-91.75 53.5 6.45358" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="facade4_441" size="9.25 16.9 11.6794" pos="-73.25 53.5 11.6794" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="block_1_2" size="22.5 21.5 0.09" pos="-27.5 53.5 -0.01" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_443" size="0.08 2.5" pos="-42.5 32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_444" size="0.08 2.5" pos="-42.5 74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_445" size="0.15 1.5" pos="-35 32.6 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_446" size="1.2" pos="-35 32.6 4.28" group="4" material="foliage"/>
    <geom name="wood_447" size="0.15 1.5" pos="-35 74.4 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_448" size="1.2" pos="-35 74.4 4.28" group="4" material="foliage"/>
    <geom name="metal_449" size="0.08 2.5" pos="-27.5 32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_450" size="0.08 2.5" pos="-27.5 74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_451" size="0.15 1.5" pos="-20 32.6 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_452" size="1.2" pos="-20 32.6 4.28" group="4" material="foliage"/>
    <geom name="wood_453" size="0.15 1.5" pos="-20 74.4 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_454" size="1.2" pos="-20 74.4 4.28" group="4" material="foliage"/>
    <geom name="metal_455" size="0.08 2.5" pos="-12.5 32.6 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_456" size="0.08 2.5" pos="-12.5 74.4 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car2_457" size="2.25 0.9 0.75" pos="-36 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_458" size="2.25 0.9 0.75" pos="-42.5 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car0_459" size="2.25 0.9 0.75" pos="-36 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_460" size="2.25 0.9 0.75" pos="-23 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_461" size="2.25 0.9 0.75" pos="-16.5 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="metal_462" size="0.08 2.5" pos="-49.4 39.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_463" size="0.08 2.5" pos="-5.6 39.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_464" size="0.15 1.5" pos="-49.4 47 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_465" size="1.2" pos="-49.4 47 4.28" group="4" material="foliage"/>
    <geom name="wood_466" size="0.15 1.5" pos="-5.6 47 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_467" size="1.2" pos="-5.6 47 4.28" group="4" material="foliage"/>
    <geom name="metal_468" size="0.08 2.5" pos="-49.4 54.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_469" size="0.08 2.5" pos="-5.6 54.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_470" size="0.15 1.5" pos="-49.4 62 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_471" size="1.2" pos="-49.4 62 4.28" group="4" material="foliage"/>
    <geom name="wood_472" size="0.15 1.5" pos="-5.6 62 1.58" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_473" size="1.2" pos="-5.6 62 4.28" group="4" material="foliage"/>
    <geom name="metal_474" size="0.08 2.5" pos="-49.4 69.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_475" size="0.08 2.5" pos="-5.6 69.5 2.58" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car2_476" size="0.9 2.25 0.75" pos="-51.2 52.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car0_477" size="0.9 2.25 0.75" pos="-51.2 59 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="facade0_478" size="17.9 5.83333 9.85922" pos="-27.5 41.8333 9.83922" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="facade2_479" size="18.5 5.83333 10.7462" pos="-27.5 53.5 10.7262" type="box" priority="1" friction="0.8 0.02 0.002" material="facade2"/>
    <geom name="facade1_480" size="17.3 5.83333 10.4597" pos="-27.5 65.1667 10.4397" type="box" priority="1" friction="0.8 0.02 0.002" material="facade1"/>
    <geom name="block_2_2" size="22.5 21.5 0.1" pos="27.5 53.5 0" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_482" size="0.08 2.5" pos="12.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_483" size="0.08 2.5" pos="12.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_484" size="0.15 1.5" pos="20 32.6 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_485" size="1.2" pos="20 32.6 4.3" group="4" material="foliage"/>
    <geom name="wood_486" size="0.15 1.5" pos="20 74.4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_487" size="1.2" pos="20 74.4 4.3" group="4" material="foliage"/>
    <geom name="metal_488" size="0.08 2.5" pos="27.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_489" size="0.08 2.5" pos="27.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_490" size="0.15 1.5" pos="35 32.6 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_491" size="1.2" pos="35 32.6 4.3" group="4" material="foliage"/>
    <geom name="wood_492" size="0.15 1.5" pos="35 74.4 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_493" size="1.2" pos="35 74.4 4.3" group="4" material="foliage"/>
    <geom name="metal_494" size="0.08 2.5" pos="42.5 32.6 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_495" size="0.08 2.5" pos="42.5 74.4 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car1_496" size="2.25 0.9 0.75" pos="12.5 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car1_497" size="2.25 0.9 0.75" pos="19 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car0_498" size="2.25 0.9 0.75" pos="32 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car1_499" size="2.25 0.9 0.75" pos="38.5 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car0_500" size="2.25 0.9 0.75" pos="19 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car3_501" size="2.25 0.9 0.75" pos="32 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car0_502" size="2.25 0.9 0.75" pos="38.5 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="metal_503" size="0.08 2.5" pos="5.6 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_504" size="0.08 2.5" pos="49.4 39.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_505" size="0.15 1.5" pos="5.6 47 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_506" size="1.2" pos="5.6 47 4.3" group="4" material="foliage"/>
    <geom name="wood_507" size="0.15 1.5" pos="49.4 47 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_508" size="1.2" pos="49.4 47 4.3" group="4" material="foliage"/>
    <geom name="metal_509" size="0.08 2.5" pos="5.6 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_510" size="0.08 2.5" pos="49.4 54.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_511" size="0.15 1.5" pos="5.6 62 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_512" size="1.2" pos="5.6 62 4.3" group="4" material="foliage"/>
    <geom name="wood_513" size="0.15 1.5" pos="49.4 62 1.6" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_514" size="1.2" pos="49.4 62 4.3" group="4" material="foliage"/>
    <geom name="metal_515" size="0.08 2.5" pos="5.6 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_516" size="0.08 2.5" pos="49.4 69.5 2.6" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car3_517" size="0.9 2.25 0.75" pos="3.8 46 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car1_518" size="0.9 2.25 0.75" pos="51.2 39.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car0_519" size="0.9 2.25 0.75" pos="51.2 52.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_520" size="0.9 2.25 0.75" pos="51.2 59 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_521" size="0.9 2.25 0.75" pos="51.2 65.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="facade0_522" size="17.3 5.83333 11.9082" pos="27.5 41.8333 11.9082" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="facade1_523" size="17.3 5.83333 10.8183" pos="27.5 53.5 10.8183" type="box" priority="1" friction="0.8 0.02 0.002" material="facade1"/>
    <geom name="facade0_524" size="18.5 5.83333 8.60052" pos="27.5 65.1667 8.60052" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="block_3_2" size="22.5 21.5 0.08" pos="82.5 53.5 -0.02" type="box" priority="1" friction="0.8 0.02 0.002" material="sidewalk"/>
    <geom name="metal_526" size="0.08 2.5" pos="67.5 32.6 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_527" size="0.08 2.5" pos="67.5 74.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_528" size="0.15 1.5" pos="75 32.6 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_529" size="1.2" pos="75 32.6 4.26" group="4" material="foliage"/>
    <geom name="wood_530" size="0.15 1.5" pos="75 74.4 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_531" size="1.2" pos="75 74.4 4.26" group="4" material="foliage"/>
    <geom name="metal_532" size="0.08 2.5" pos="82.5 32.6 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_533" size="0.08 2.5" pos="82.5 74.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_534" size="0.15 1.5" pos="90 32.6 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_535" size="1.2" pos="90 32.6 4.26" group="4" material="foliage"/>
    <geom name="wood_536" size="0.15 1.5" pos="90 74.4 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_537" size="1.2" pos="90 74.4 4.26" group="4" material="foliage"/>
    <geom name="metal_538" size="0.08 2.5" pos="97.5 32.6 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_539" size="0.08 2.5" pos="97.5 74.4 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car0_540" size="2.25 0.9 0.75" pos="67.5 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car1_541" size="2.25 0.9 0.75" pos="74 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car2_542" size="2.25 0.9 0.75" pos="80.5 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_543" size="2.25 0.9 0.75" pos="87 30.8 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car3_544" size="2.25 0.9 0.75" pos="74 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car2_545" size="2.25 0.9 0.75" pos="80.5 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car0_546" size="2.25 0.9 0.75" pos="87 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car3_547" size="2.25 0.9 0.75" pos="93.5 76.2 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="metal_548" size="0.08 2.5" pos="60.6 39.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_549" size="0.08 2.5" pos="104.4 39.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_550" size="0.15 1.5" pos="60.6 47 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_551" size="1.2" pos="60.6 47 4.26" group="4" material="foliage"/>
    <geom name="wood_552" size="0.15 1.5" pos="104.4 47 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_553" size="1.2" pos="104.4 47 4.26" group="4" material="foliage"/>
    <geom name="metal_554" size="0.08 2.5" pos="60.6 54.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_555" size="0.08 2.5" pos="104.4 54.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="wood_556" size="0.15 1.5" pos="60.6 62 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_557" size="1.2" pos="60.6 62 4.26" group="4" material="foliage"/>
    <geom name="wood_558" size="0.15 1.5" pos="104.4 62 1.56" type="cylinder" priority="1" friction="0.8 0.02 0.002" material="wood"/>
    <geom name="foliage_559" size="1.2" pos="104.4 62 4.26" group="4" material="foliage"/>
    <geom name="metal_560" size="0.08 2.5" pos="60.6 69.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="metal_561" size="0.08 2.5" pos="104.4 69.5 2.56" type="cylinder" priority="1" friction="0.6 0.02 0.002" material="metal"/>
    <geom name="car2_562" size="0.9 2.25 0.75" pos="58.8 39.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car2_563" size="0.9 2.25 0.75" pos="58.8 46 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_564" size="0.9 2.25 0.75" pos="58.8 52.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car0_565" size="0.9 2.25 0.75" pos="58.8 59 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car0"/>
    <geom name="car2_566" size="0.9 2.25 0.75" pos="58.8 65.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car2"/>
    <geom name="car3_567" size="0.9 2.25 0.75" pos="106.2 39.5 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="car1_568" size="0.9 2.25 0.75" pos="106.2 46 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car1"/>
    <geom name="car3_569" size="0.9 2.25 0.75" pos="106.2 59 0.75" type="box" priority="1" friction="0.6 0.02 0.002" material="car3"/>
    <geom name="facade4_570" size="9.25 10.5 6.39528" pos="73.25 60.5 6.35528" type="box" priority="1" friction="0.8 0.02 0.002" material="facade4"/>
    <geom name="facade0_571" size="9.25 10.5 5.89894" pos="91.75 60.5 5.85894" type="box" priority="1" friction="0.8 0.02 0.002" material="facade0"/>
    <geom name="yard" size="16.5 3.25 0.035" pos="82.5 40.25 0.045" type="box" priority="1" friction="0.55 0.02 0.004" material="gravel"/>
    <geom name="dock_50cm" size="7.5 3 0.275" pos="77.5 47 0.285" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <geom name="step_20cm" size="4 3 0.125" pos="92 47 0.135" type="box" priority="1" friction="0.8 0.02 0.002" material="concrete"/>
    <light pos="0 0 80" dir="0.282216 0.188144 -0.940721" type="directional"/>
  </worldbody>
</mujoco>
