<!-- Three coupled van der Pol oscillators (eq. 1 extended, docs/method.md §8.1).

     m_i q̈_i + μ_i (q1² + q2² + q3² − c) q̇_i + k_i q_i + β_i q_i³ + λ_i q_i⁵ = F_i + Fd_i

     The masses are the bodies' only inertia; every other term of eq. 1 is written into
     qfrc_passive by rfptbench's mjcb_passive hook from the numerics below, so this file is
     the single source of the plant.

     Physics only: what the dynamics need and nothing else (no geoms, lights or
     cameras; each would cost every step of every run). The renderer draws the plant with
     vdp_chain3_scene.xml, which includes this file. -->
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

  <worldbody>
    <body name="osc1" pos="0 0.55 0">
      <joint name="slide1" type="slide" axis="1 0 0" damping="0" armature="0" limited="false"/>
      <inertial pos="0 0 0" mass="10" diaginertia="0.1 0.1 0.1"/>
    </body>
    <body name="osc2" pos="0 0 0">
      <joint name="slide2" type="slide" axis="1 0 0" damping="0" armature="0" limited="false"/>
      <inertial pos="0 0 0" mass="15" diaginertia="0.1 0.1 0.1"/>
    </body>
    <body name="osc3" pos="0 -0.55 0">
      <joint name="slide3" type="slide" axis="1 0 0" damping="0" armature="0" limited="false"/>
      <inertial pos="0 0 0" mass="12" diaginertia="0.1 0.1 0.1"/>
    </body>
  </worldbody>

  <actuator>
    <motor name="motor1" joint="slide1" gear="1" ctrllimited="false"/>
    <motor name="motor2" joint="slide2" gear="1" ctrllimited="false"/>
    <motor name="motor3" joint="slide3" gear="1" ctrllimited="false"/>
  </actuator>
</mujoco>
