<!-- Three coupled van der Pol oscillators (eq. 1 extended, docs/method.md §8.1).

     m_i q̈_i + μ_i (q1² + q2² + q3² − c) q̇_i + k_i q_i + β_i q_i³ + λ_i q_i⁵ = F_i + Fd_i

     The masses are the bodies' only inertia; every other term of eq. 1 is written into
     qfrc_passive by rfptbench's mjcb_passive hook from the numerics below, so this file is
     the single source of the plant. The ghosts are mocap bodies that the renderer moves
     along the nominal trajectory; they have no collision and no influence on the dynamics. -->
<mujoco model="vdp_chain3">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="1e-4" integrator="Euler" gravity="0 0 0">
    <flag contact="disable"/>
  </option>
  <size nuserdata="0"/>

  <custom>
    <!-- Which of rfptbench's plants this file is (`rfptbench list`). -->
    <text name="rfpt_plant" data="vdp_chain3"/>
    <numeric name="osc1_damping_mu" data="1"/>
    <numeric name="osc1_limit_cycle_c" data="3"/>
    <numeric name="osc1_stiffness_k" data="100"/>
    <numeric name="osc1_cubic_stiffness_beta" data="1"/>
    <numeric name="osc1_quintic_stiffness_lambda" data="2"/>
    <numeric name="osc2_damping_mu" data="2"/>
    <numeric name="osc2_limit_cycle_c" data="3"/>
    <numeric name="osc2_stiffness_k" data="120"/>
    <numeric name="osc2_cubic_stiffness_beta" data="2"/>
    <numeric name="osc2_quintic_stiffness_lambda" data="3"/>
    <numeric name="osc3_damping_mu" data="1.5"/>
    <numeric name="osc3_limit_cycle_c" data="3"/>
    <numeric name="osc3_stiffness_k" data="90"/>
    <numeric name="osc3_cubic_stiffness_beta" data="1.5"/>
    <numeric name="osc3_quintic_stiffness_lambda" data="2.5"/>
  </custom>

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

    <body name="osc1" pos="0 0.55 0">
      <joint name="slide1" type="slide" axis="1 0 0" damping="0" armature="0" limited="false"/>
      <inertial pos="0 0 0" mass="10" diaginertia="0.1 0.1 0.1"/>
      <geom name="osc1_block" type="box" size="0.09 0.09 0.09" material="osc1"/>
    </body>
    <body name="osc2" pos="0 0 0">
      <joint name="slide2" type="slide" axis="1 0 0" damping="0" armature="0" limited="false"/>
      <inertial pos="0 0 0" mass="15" diaginertia="0.1 0.1 0.1"/>
      <geom name="osc2_block" type="box" size="0.1 0.1 0.1" material="osc2"/>
    </body>

    <body name="osc3" pos="0 -0.55 0">
      <joint name="slide3" type="slide" axis="1 0 0" damping="0" armature="0" limited="false"/>
      <inertial pos="0 0 0" mass="12" diaginertia="0.1 0.1 0.1"/>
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

  <actuator>
    <motor name="motor1" joint="slide1" gear="1" ctrllimited="false"/>
    <motor name="motor2" joint="slide2" gear="1" ctrllimited="false"/>
    <motor name="motor3" joint="slide3" gear="1" ctrllimited="false"/>
  </actuator>
</mujoco>
