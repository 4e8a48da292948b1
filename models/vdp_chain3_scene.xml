<!-- The render scene of vdp_chain3.xml (rfptbench render): that file, included as it is,
     plus what only the video needs: floor, rails, wall, origin marks, a light, the
     side camera, the oscillators' blocks as mocap bodies display<i> that the renderer
     puts where the physics bodies are, and the translucent ghosts ghost<i> it moves
     along the nominal trajectory. Nothing here changes the dynamics: episodes, sweeps
     and benchmarks load vdp_chain3.xml. -->
<mujoco model="vdp_chain3_scene">
  <include file="vdp_chain3.xml"/>

  <visual>
    <global offwidth="1920" offheight="1080" fovy="35"/>
    <quality shadowsize="2048" offsamples="4"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <map znear="0.05" zfar="50"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.86 0.87 0.89" rgb2="0.78 0.80 0.83"
             width="512" height="512" mark="edge" markrgb="0.7 0.72 0.75"/>
    <material name="floor" texture="grid" texrepeat="8 4" reflectance="0.08"/>
    <material name="rail" rgba="0.45 0.47 0.50 1" specular="0.6" shininess="0.6"/>
    <material name="wall" rgba="0.30 0.32 0.36 1"/>
    <material name="osc1" rgba="0.12 0.42 0.85 1" specular="0.4" shininess="0.5"/>
    <material name="osc2" rgba="0.90 0.45 0.10 1" specular="0.4" shininess="0.5"/>
    <material name="ghost1" rgba="0.12 0.42 0.85 0.28"/>
    <material name="ghost2" rgba="0.90 0.45 0.10 0.28"/>
    <material name="osc3" rgba="0.20 0.65 0.30 1" specular="0.4" shininess="0.5"/>
    <material name="ghost3" rgba="0.20 0.65 0.30 0.28"/>
    <material name="origin" rgba="0.15 0.15 0.15 1"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0"/>
  </default>

  <worldbody>
    <light name="key" pos="0 -2 4" dir="0 0.45 -1" directional="true" castshadow="true"
           diffuse="0.55 0.55 0.55"/>
    <geom name="floor" type="plane" pos="0 0 -0.25" size="3 1.5 0.05" material="floor"/>
    <geom name="rail1" type="capsule" fromto="-2.2 0.55 0 2.2 0.55 0" size="0.015" material="rail"/>
    <geom name="rail2" type="capsule" fromto="-2.2 0 0 2.2 0 0" size="0.015" material="rail"/>
    <geom name="rail3" type="capsule" fromto="-2.2 -0.55 0 2.2 -0.55 0" size="0.015" material="rail"/>
    <geom name="wall" type="box" pos="-2.25 0 -0.05" size="0.03 0.85 0.2" material="wall"/>
    <geom name="origin1" type="box" pos="0 0.55 -0.12" size="0.006 0.08 0.006" material="origin"/>
    <geom name="origin2" type="box" pos="0 0 -0.12" size="0.006 0.08 0.006" material="origin"/>
    <geom name="origin3" type="box" pos="0 -0.55 -0.12" size="0.006 0.08 0.006" material="origin"/>

    <body name="display1" mocap="true" pos="0 0.55 0">
      <geom name="osc1_block" type="box" size="0.09 0.09 0.09" material="osc1"/>
    </body>
    <body name="display2" mocap="true" pos="0 0 0">
      <geom name="osc2_block" type="box" size="0.1 0.1 0.1" material="osc2"/>
    </body>
    <body name="display3" mocap="true" pos="0 -0.55 0">
      <geom name="osc3_block" type="box" size="0.095 0.095 0.095" material="osc3"/>
    </body>

    <body name="ghost1" mocap="true" pos="0 0.55 0">
      <geom name="ghost1_block" type="box" size="0.095 0.095 0.095" material="ghost1" group="1"/>
    </body>
    <body name="ghost2" mocap="true" pos="0 0 0">
      <geom name="ghost2_block" type="box" size="0.105 0.105 0.105" material="ghost2" group="1"/>
    </body>

    <body name="ghost3" mocap="true" pos="0 -0.55 0">
      <geom name="ghost3_block" type="box" size="0.1 0.1 0.1" material="ghost3" group="1"/>
    </body>

    <camera name="side" mode="fixed" pos="0 -5.2 1.9" xyaxes="1 0 0 0 0.33 0.944"/>
  </worldbody>
</mujoco>
