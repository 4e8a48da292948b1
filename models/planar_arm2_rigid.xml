<!-- The two-link arm of models/planar_arm2.xml (docs/method.md §8.2) as method §13's generic
     rigid-body plant: the same bodies, joints, masses, damping, timestep and motors, but no
     rfpt_plant tag, so the loader gives it the generic plant (Θ: 10 inertial parameters for
     each of the two links, damping and armature for each joint, P = 24; Y from the engine's
     kinematics) instead of the hand-derived regressor of §8.2 (7 lumped parameters). The
     two parameterisations give the same forces (tests/rigid_regressor_test.cc holds
     Y_generic Θ_generic = Y_arm Θ_arm on this file), so the two plants differ only in what
     the controllers learn.

     Two hinges about −y (a positive q turns a link from +x towards +z), in the vertical x–z
     plane, q = 0 with both links along +x. The links are capsules whose inertia MuJoCo
     computes from their shape. Unlike planar_arm2.xml's, the geoms are in the default
     group: this file has no render scene, and `render` draws it with its own geoms (their
     contacts are off). -->
<mujoco model="planar_arm2_rigid">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="1e-4" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="shoulder" type="hinge" axis="0 -1 0" damping="0.5" armature="0"
             limited="false"/>
      <geom name="link1_capsule" type="capsule" fromto="0 0 0 1.0 0 0" size="0.04"
            mass="8" contype="0" conaffinity="0"/>
      <body name="link2" pos="1.0 0 0">
        <joint name="elbow" type="hinge" axis="0 -1 0" damping="0.3" armature="0"
               limited="false"/>
        <geom name="link2_capsule" type="capsule" fromto="0 0 0 0.8 0 0" size="0.04"
              mass="5" contype="0" conaffinity="0"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="motor1" joint="shoulder" gear="1" ctrllimited="false"/>
    <motor name="motor2" joint="elbow" gear="1" ctrllimited="false"/>
  </actuator>
</mujoco>
