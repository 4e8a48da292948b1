<!-- The render scene of planar_arm2.xml (rfptbench render): that file, included as it is,
     plus what only the video needs: a floor, the arm's base, a backdrop disc that marks the
     arm's reach (and frames the camera), a light, the camera looking at the x–z plane, the
     links as mocap bodies display<i> that the renderer puts where the physics links are,
     and the translucent ghost arm ghost<i> it poses on the nominal trajectory. Nothing here
     changes the dynamics: episodes, sweeps and benchmarks load planar_arm2.xml. -->
<mujoco model="planar_arm2_scene">
  <include file="planar_arm2.xml"/>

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
    <material name="base" rgba="0.30 0.32 0.36 1" specular="0.3"/>
    <material name="reach" rgba="0.55 0.58 0.63 0.45"/>
    <material name="joint" rgba="0.15 0.15 0.15 1" specular="0.5" shininess="0.5"/>
    <material name="link1" rgba="0.12 0.42 0.85 1" specular="0.4" shininess="0.5"/>
    <material name="link2" rgba="0.90 0.45 0.10 1" specular="0.4" shininess="0.5"/>
    <material name="ghost1" rgba="0.12 0.42 0.85 0.28"/>
    <material name="ghost2" rgba="0.90 0.45 0.10 0.28"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0"/>
  </default>

  <worldbody>
    <light name="key" pos="0 -3 4" dir="0 0.6 -1" directional="true" castshadow="true"
           diffuse="0.55 0.55 0.55"/>
    <geom name="floor" type="plane" pos="0 0 -2.0" size="4 2 0.05" material="floor"/>
    <!-- The reach of the arm (l1 + l2 = 1.8 m), behind the plane it moves in. -->
    <geom name="reach" type="cylinder" pos="0 0.3 0" quat="0.7071068 0.7071068 0 0"
          size="1.85 0.01" material="reach"/>
    <geom name="base" type="box" pos="0 0.18 -1.0" size="0.06 0.06 1.0" material="base"/>
    <geom name="shoulder_mount" type="cylinder" pos="0 0.1 0" quat="0.7071068 0.7071068 0 0"
          size="0.07 0.08" material="base"/>

    <body name="display1" mocap="true">
      <geom name="link1_drawn" type="capsule" fromto="0 0 0 1.0 0 0" size="0.045"
            material="link1"/>
      <geom name="shoulder_drawn" type="cylinder" quat="0.7071068 0.7071068 0 0"
            size="0.06 0.06" material="joint"/>
    </body>
    <body name="display2" mocap="true">
      <geom name="link2_drawn" type="capsule" fromto="0 0 0 0.8 0 0" size="0.045"
            material="link2"/>
      <geom name="elbow_drawn" type="cylinder" quat="0.7071068 0.7071068 0 0"
            size="0.055 0.06" material="joint"/>
    </body>

    <body name="ghost1" mocap="true">
      <geom name="ghost1_link" type="capsule" fromto="0 0 0 1.0 0 0" size="0.05"
            material="ghost1" group="1"/>
    </body>
    <body name="ghost2" mocap="true">
      <geom name="ghost2_link" type="capsule" fromto="0 0 0 0.8 0 0" size="0.05"
            material="ghost2" group="1"/>
    </body>

    <camera name="side" mode="fixed" pos="0 -7.5 0" xyaxes="1 0 0 0 0 1"/>
  </worldbody>
</mujoco>
