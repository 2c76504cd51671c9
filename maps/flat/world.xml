<mujoco model="flat">
  <compiler angle="radian"/>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.55 0.55 0.55" rgb2="0.5 0.5 0.5"
             width="512" height="512"/>
    <material name="paving" texture="grid" texrepeat="50 50"/>
  </asset>
  <worldbody>
    <light pos="0 0 30" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="box" size="50 50 0.05" pos="0 0 -0.05" material="paving"
          friction="0.8 0.02 0.002" priority="1"/>
  </worldbody>
</mujoco>
