<!-- single_hinge.xml: one free hinge for single_hinge.py. A body of 0.05 kg·m² about the z hinge
     (the SEA's load), no gravity, no joint damping, armature or friction (the SEA's motor inertia
     and friction are inside the SEA model), MuJoCo's Euler integrator at 1 ms (the integrator
     sea_joint.mujoco.SeaActuators needs). -->
<mujoco model="single_hinge">
  <compiler angle="radian"/>
  <option timestep="0.001" integrator="Euler" gravity="0 0 0"/>
  <worldbody>
    <body name="link">
      <inertial pos="0 0 0" mass="1" diaginertia="0.05 0.05 0.05"/>
      <joint name="hinge" type="hinge" axis="0 0 1" damping="0" armature="0" frictionloss="0"/>
      <geom type="box" size="0.1 0.01 0.01" pos="0.1 0 0" contype="0" conaffinity="0" mass="0"/>
    </body>
  </worldbody>
</mujoco>
