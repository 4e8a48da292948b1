<!-- A two-link arm under gravity (docs/method.md §8.2): two hinge joints with axes
     parallel to y, moving in the vertical x–z plane; q = 0 with both links along +x.

     M(q) q̈ + C(q, q̇) q̇ + G(q) + B q̇ = τ + τd

     Unlike the van der Pol plants, every term is the engine's own: the inertia, Coriolis
     and gravity forces come from MuJoCo's multibody dynamics and B from the joints'
     damping, so rfptbench adds no passive force. The hinge axes point along −y, so that a
     positive q turns a link from +x towards +z (anticlockwise as the camera sees it).

     Each link is a capsule whose mass is given and whose centre of mass and inertia
     MuJoCo computes from its shape; Θ_true is read from the compiled model. The geoms
     are in group 3 (hidden): they are here for their inertia only, contacts are off,
     and the renderer draws the arm with planar_arm2_scene.xml, which includes this file. -->
<mujoco model="planar_arm2">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="1e-4" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <custom>
    <!-- Which of rfptbench's plants this file is (`rfptbench list`). -->
    <text name="rfpt_plant" data="planar_arm2"/>
  </custom>

  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="shoulder" type="hinge" axis="0 -1 0" damping="0.5" armature="0"
             limited="false"/>
      <geom name="link1_capsule" type="capsule" fromto="0 0 0 1.0 0 0" size="0.04"
            mass="8" group="3" contype="0" conaffinity="0"/>
      <body name="link2" pos="1.0 0 0">
        <joint name="elbow" type="hinge" axis="0 -1 0" damping="0.3" armature="0"
               limited="false"/>
        <geom name="link2_capsule" type="capsule" fromto="0 0 0 0.8 0 0" size="0.04"
              mass="5" group="3" contype="0" conaffinity="0"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="motor1" joint="shoulder" gear="1" ctrllimited="false"/>
    <motor name="motor2" joint="elbow" gear="1" ctrllimited="false"/>
  </actuator>
</mujoco>
