<!-- ismc 0.1.0: the Stewart platform of scenario 'paper' as a MuJoCo multibody (plant.engine: mujoco).
     Generated from the resolved scenario; legs: lower body on a universal joint (two
     hinges), upper body on a slide joint driven by a motor (the leg force), platform on a
     free joint, closed to each leg by a connect constraint. Open it in MuJoCo's viewer.
     The Coulomb friction term is applied by ismc as a force on each slide joint. -->
<mujoco model="ismc-stewart-paper">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.0001" gravity="0 0 -9.81" integrator="RK4" solver="Newton" iterations="20" tolerance="1e-12" jacobian="dense">
    <flag contact="disable"/>
  </option>
  <default>
    <geom contype="0" conaffinity="0" group="1"/>
    <equality solref="0.0002 1" solimp="0.9999 0.9999 0.001 0.5 2"/>
  </default>
  <worldbody>
    <geom name="base" type="cylinder" size="0.8 0.01" pos="0 0 -0.01" rgba="0.5 0.5 0.5 1"/>
    <body name="lower_1" pos="0.692820323027551 0.39999999999999997 0" quat="0.9401470026460123 0.10594912523391604 -0.03626983935325879 -0.3218429664155734">
      <joint name="base_1_hinge_1" type="hinge" axis="1 0 0"/>
      <joint name="base_1_hinge_2" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.15" mass="4.4" diaginertia="0.033 0.033 0.0022"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.9231540294169485" size="0.03" rgba="0.2 0.4 0.8 1"/>
      <body name="upper_1" pos="0 0 1.5385900490282476">
        <joint name="leg_1" type="slide" axis="0 0 1" damping="20"/>
        <inertial pos="0 0 -0.75" mass="4.4" diaginertia="0.8250000000000001 0.8250000000000001 0.0198"/>
        <geom type="capsule" fromto="0 0 -0.9231540294169485 0 0 0" size="0.02" rgba="0.8 0.4 0.2 1"/>
      </body>
    </body>
    <body name="lower_2" pos="4.898587196589413e-17 0.8 0" quat="0.975112670791029 0.1098895536379396 -0.021563960345855396 -0.19134931637777788">
      <joint name="base_2_hinge_1" type="hinge" axis="1 0 0"/>
      <joint name="base_2_hinge_2" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.15" mass="4.4" diaginertia="0.033 0.033 0.0022"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.9231540294169485" size="0.03" rgba="0.2 0.4 0.8 1"/>
      <body name="upper_2" pos="0 0 1.5385900490282476">
        <joint name="leg_2" type="slide" axis="0 0 1" damping="20"/>
        <inertial pos="0 0 -0.75" mass="4.4" diaginertia="0.8250000000000001 0.8250000000000001 0.0198"/>
        <geom type="capsule" fromto="0 0 -0.9231540294169485 0 0 0" size="0.02" rgba="0.8 0.4 0.2 1"/>
      </body>
    </body>
    <body name="lower_3" pos="-0.692820323027551 0.39999999999999997 0" quat="0.7487976862682344 0.08438516488806068 0.07361971428468085 0.6532697043754558">
      <joint name="base_3_hinge_1" type="hinge" axis="1 0 0"/>
      <joint name="base_3_hinge_2" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.15" mass="4.4" diaginertia="0.033 0.033 0.0022"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.9231540294169485" size="0.03" rgba="0.2 0.4 0.8 1"/>
      <body name="upper_3" pos="0 0 1.5385900490282476">
        <joint name="leg_3" type="slide" axis="0 0 1" damping="20"/>
        <inertial pos="0 0 -0.75" mass="4.4" diaginertia="0.8250000000000001 0.8250000000000001 0.0198"/>
        <geom type="capsule" fromto="0 0 -0.9231540294169485 0 0 0" size="0.02" rgba="0.8 0.4 0.2 1"/>
      </body>
    </body>
    <body name="lower_4" pos="-0.6928203230275509 -0.40000000000000013 0" quat="0.6532697043754556 0.07361971428468078 0.08438516488806068 0.7487976862682346">
      <joint name="base_4_hinge_1" type="hinge" axis="1 0 0"/>
      <joint name="base_4_hinge_2" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.15" mass="4.4" diaginertia="0.033 0.033 0.0022"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.9231540294169485" size="0.03" rgba="0.2 0.4 0.8 1"/>
      <body name="upper_4" pos="0 0 1.5385900490282476">
        <joint name="leg_4" type="slide" axis="0 0 1" damping="20"/>
        <inertial pos="0 0 -0.75" mass="4.4" diaginertia="0.8250000000000001 0.8250000000000001 0.0198"/>
        <geom type="capsule" fromto="0 0 -0.9231540294169485 0 0 0" size="0.02" rgba="0.8 0.4 0.2 1"/>
      </body>
    </body>
    <body name="lower_5" pos="-1.4695761589768238e-16 -0.8 0" quat="-0.19134931637777747 -0.02156396034585534 0.10988955363793958 0.9751126707910291">
      <joint name="base_5_hinge_1" type="hinge" axis="1 0 0"/>
      <joint name="base_5_hinge_2" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.15" mass="4.4" diaginertia="0.033 0.033 0.0022"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.9231540294169485" size="0.03" rgba="0.2 0.4 0.8 1"/>
      <body name="upper_5" pos="0 0 1.5385900490282476">
        <joint name="leg_5" type="slide" axis="0 0 1" damping="20"/>
        <inertial pos="0 0 -0.75" mass="4.4" diaginertia="0.8250000000000001 0.8250000000000001 0.0198"/>
        <geom type="capsule" fromto="0 0 -0.9231540294169485 0 0 0" size="0.02" rgba="0.8 0.4 0.2 1"/>
      </body>
    </body>
    <body name="lower_6" pos="0.6928203230275507 -0.40000000000000036 0" quat="-0.3218429664155727 -0.03626983935325871 0.1059491252339161 0.9401470026460125">
      <joint name="base_6_hinge_1" type="hinge" axis="1 0 0"/>
      <joint name="base_6_hinge_2" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 0.15" mass="4.4" diaginertia="0.033 0.033 0.0022"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.9231540294169485" size="0.03" rgba="0.2 0.4 0.8 1"/>
      <body name="upper_6" pos="0 0 1.5385900490282476">
        <joint name="leg_6" type="slide" axis="0 0 1" damping="20"/>
        <inertial pos="0 0 -0.75" mass="4.4" diaginertia="0.8250000000000001 0.8250000000000001 0.0198"/>
        <geom type="capsule" fromto="0 0 -0.9231540294169485 0 0 0" size="0.02" rgba="0.8 0.4 0.2 1"/>
      </body>
    </body>
    <body name="platform" pos="0 0 1.5">
      <freejoint name="platform"/>
      <inertial pos="0 0 0" mass="40" diaginertia="2.5 2.5 5"/>
      <geom type="cylinder" size="0.5 0.01" rgba="0.3 0.7 0.3 0.8"/>
    </body>
  </worldbody>
  <equality>
    <connect name="platform_joint_1" body1="upper_1" body2="platform" anchor="0 0 0"/>
    <connect name="platform_joint_2" body1="upper_2" body2="platform" anchor="0 0 0"/>
    <connect name="platform_joint_3" body1="upper_3" body2="platform" anchor="0 0 0"/>
    <connect name="platform_joint_4" body1="upper_4" body2="platform" anchor="0 0 0"/>
    <connect name="platform_joint_5" body1="upper_5" body2="platform" anchor="0 0 0"/>
    <connect name="platform_joint_6" body1="upper_6" body2="platform" anchor="0 0 0"/>
  </equality>
  <actuator>
    <motor name="leg_1" joint="leg_1" gear="1"/>
    <motor name="leg_2" joint="leg_2" gear="1"/>
    <motor name="leg_3" joint="leg_3" gear="1"/>
    <motor name="leg_4" joint="leg_4" gear="1"/>
    <motor name="leg_5" joint="leg_5" gear="1"/>
    <motor name="leg_6" joint="leg_6" gear="1"/>
  </actuator>
</mujoco>
