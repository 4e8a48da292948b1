<!-- A six-joint arm for the generic rigid-body plant (method §13): waist (z), shoulder and
     elbow (pitch), and a spherical wrist of three hinges (roll, pitch, roll) carrying a
     box-shaped tool whose principal axes are turned against the link frame (so the
     products of inertia of Θ are not zero). Gravity along −z, damping and armature on
     every joint. No rfpt_plant tag: the plant is the generic one. -->
<mujoco model="arm6">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="1e-4" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <default>
    <geom contype="0" conaffinity="0"/>
  </default>

  <worldbody>
    <body name="base" pos="0 0 0.05">
      <joint name="waist" type="hinge" axis="0 0 1" damping="1.0" armature="0.1"/>
      <geom type="cylinder" fromto="0 0 0 0 0 0.25" size="0.07" mass="5"/>
      <body name="upper_arm" pos="0 0 0.25">
        <joint name="shoulder" type="hinge" axis="0 1 0" damping="0.8" armature="0.08"/>
        <geom type="capsule" fromto="0 0 0 0.45 0 0" size="0.05" mass="3.5"/>
        <body name="forearm" pos="0.45 0 0">
          <joint name="elbow" type="hinge" axis="0 1 0" damping="0.5" armature="0.05"/>
          <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.04" mass="2"/>
          <body name="wrist1" pos="0.4 0 0">
            <joint name="wrist_roll" type="hinge" axis="1 0 0" damping="0.1"
                   armature="0.01"/>
            <geom type="cylinder" fromto="0 0 0 0.08 0 0" size="0.035" mass="0.6"/>
            <body name="wrist2" pos="0.08 0 0">
              <joint name="wrist_pitch" type="hinge" axis="0 1 0" damping="0.1"
                     armature="0.01"/>
              <geom type="cylinder" fromto="0 0 0 0.06 0 0" size="0.03" mass="0.4"/>
              <body name="tool" pos="0.06 0 0">
                <joint name="wrist_roll2" type="hinge" axis="1 0 0" damping="0.05"
                       armature="0.005"/>
                <geom type="box" pos="0.05 0.01 -0.02" euler="0.3 0.5 0.2"
                      size="0.05 0.03 0.015" mass="0.5"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="waist_motor" joint="waist" gear="1"/>
    <motor name="shoulder_motor" joint="shoulder" gear="1"/>
    <motor name="elbow_motor" joint="elbow" gear="1"/>
    <motor name="wrist_roll_motor" joint="wrist_roll" gear="1"/>
    <motor name="wrist_pitch_motor" joint="wrist_pitch" gear="1"/>
    <motor name="wrist_roll2_motor" joint="wrist_roll2" gear="1"/>
  </actuator>
</mujoco>
