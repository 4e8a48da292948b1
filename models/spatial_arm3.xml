<!-- A three-joint spatial arm for the generic rigid-body plant (method §13): a waist about
     the vertical z axis, a shoulder and an elbow about horizontal axes, gravity along −z.
     The links are capsules whose inertia MuJoCo computes from their shape (centres of mass
     off the joint axes, so every part of M, C and g is exercised); joint damping and
     armature enter Θ. No rfpt_plant tag: the plant is the generic one. -->
<mujoco model="spatial_arm3">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="1e-4" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <worldbody>
    <body name="base_link" pos="0 0 0.1">
      <joint name="waist" type="hinge" axis="0 0 1" damping="0.8" armature="0.05"/>
      <geom type="cylinder" fromto="0 0 0 0 0 0.3" size="0.08" mass="4" contype="0"
            conaffinity="0"/>
      <body name="upper_arm" pos="0 0.1 0.3">
        <joint name="shoulder" type="hinge" axis="0 1 0" damping="0.5" armature="0.02"/>
        <geom type="capsule" fromto="0 0 0 0.6 0 0.1" size="0.05" mass="3" contype="0"
              conaffinity="0"/>
        <body name="forearm" pos="0.6 0 0.1" euler="0.2 0 0">
          <joint name="elbow" type="hinge" axis="0 1 0" damping="0.3" armature="0.01"/>
          <geom type="capsule" fromto="0 0 0 0.5 0.05 0" size="0.04" mass="1.5"
                contype="0" conaffinity="0"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="waist_motor" joint="waist" gear="1"/>
    <motor name="shoulder_motor" joint="shoulder" gear="1"/>
    <motor name="elbow_motor" joint="elbow" gear="1"/>
  </actuator>
</mujoco>
