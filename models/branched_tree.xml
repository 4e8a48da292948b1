<!-- A branched tree for the generic rigid-body plant (method §13): a turntable (hinge z)
     carries two branches. The left one rises on a slide joint (a prismatic lift among the
     hinges) and swings a pendulum; the right one is a two-hinge chain whose first body
     turns about two axes at once (two hinges in one body, applied in order) and hangs a
     massless spacer body between its links. Gravity along −z, damping and armature on
     every joint. No rfpt_plant tag: the plant is the generic one. -->
<mujoco model="branched_tree">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="1e-4" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>

  <default>
    <geom contype="0" conaffinity="0"/>
  </default>

  <worldbody>
    <body name="turntable" pos="0 0 0.2">
      <joint name="turn" type="hinge" axis="0 0 1" damping="0.6" armature="0.05"/>
      <geom type="box" size="0.3 0.1 0.05" mass="4"/>
      <body name="lift" pos="0.25 0 0.05">
        <joint name="lift" type="slide" axis="0 0 1" damping="2.0" armature="0.2"/>
        <geom type="box" pos="0 0 0.1" size="0.04 0.04 0.1" mass="1.5"/>
        <body name="pendulum" pos="0 0 0.2">
          <joint name="swing" type="hinge" axis="1 0 0" damping="0.2" armature="0.01"/>
          <geom type="capsule" fromto="0 0 0 0 0.1 -0.3" size="0.03" mass="0.8"/>
        </body>
      </body>
      <body name="right_upper" pos="-0.25 0 0.05" euler="0 0.3 0">
        <joint name="right_yaw" type="hinge" axis="0 0 1" damping="0.3" armature="0.02"/>
        <joint name="right_pitch" type="hinge" axis="0 1 0" pos="0 0 0.02" damping="0.3"
               armature="0.02"/>
        <geom type="capsule" fromto="0 0 0 -0.35 0 0.05" size="0.035" mass="1.2"/>
        <body name="spacer" pos="-0.35 0 0.05">
          <body name="right_lower" pos="-0.02 0.01 0" euler="0.1 0 0.4">
            <joint name="right_elbow" type="hinge" axis="0 1 0" damping="0.2"
                   armature="0.01"/>
            <geom type="capsule" fromto="0 0 0 -0.3 0 -0.05" size="0.03" mass="0.7"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="turn_motor" joint="turn" gear="1"/>
    <motor name="lift_motor" joint="lift" gear="1"/>
    <motor name="swing_motor" joint="swing" gear="1"/>
    <motor name="right_yaw_motor" joint="right_yaw" gear="1"/>
    <motor name="right_pitch_motor" joint="right_pitch" gear="1"/>
    <motor name="right_elbow_motor" joint="right_elbow" gear="1"/>
  </actuator>
</mujoco>
