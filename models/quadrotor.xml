<!--
  Quadrotor template of swarmsim: a Skydio-X2-like airframe, loadable as it is by MuJoCo 2.2.2
  (mujoco-simulate models/quadrotor.xml shows it hovering unpowered onto the ground).

  swarmsim copies the part between "BEGIN drone body" and "END drone body" once per drone, renaming
  "drone" to "drone<i>" and replacing pos="0 0 1" by the drone's start, and the same for the
  actuators; the tracker reads mass, inertia, rotor positions, thrust limits and the yaw moment
  coefficient back from the compiled model, so this file is the one place they are set.

  Physical parameters (SI units). Source: the Skydio X2 model of MuJoCo Menagerie
  (google-deepmind/mujoco_menagerie, skydio_x2/x2.xml), simplified to one rotor height:
    mass            1.325 kg       4 rotor assemblies of 0.25 kg + a 0.325 kg fuselage
    inertia         Ixx 0.0359, Iyy 0.0247, Izz 0.0605 kg m^2 about the centre of mass, from
                    the rotors as ellipsoids of semi-axes 0.13 x 0.13 x 0.01 m at (+-0.14, +-0.18, 0)
                    m and the fuselage as an ellipsoid of 0.16 x 0.04 x 0.02 m at the centre
    arm             rotor hubs at x = +-0.14 m, y = +-0.18 m (0.228 m from the centre)
    rotor thrust    0 to 13 N each (ctrlrange), 52 N in all: thrust-to-weight 52 / (1.325 * 9.81)
                    = 4.0
    yaw moment      0.0201 N m per N of thrust (gear[5]); rotors 0 and 2 turn one way, 1 and 3
                    the other (diagonal pairs), as in the Menagerie model
  Air drag: MuJoCo's ellipsoid fluid model (fluidshape="ellipsoid") on the hull, with the air
  density and viscosity of <option> (1.204 kg/m^3, 1.81e-5 Pa s: dry air at 20 C, 1 atm). The
  hull is a box of half-sizes 0.27 x 0.31 x 0.04 m covering the rotor discs; it is the one
  collision geom of a drone. Everything else (rotor discs, arms, fuselage) is a site: visual only.

  The block "drone rotors and drag" (drag ellipsoid, fuselage, arms, rotor sites) is what MuJoCo
  needs to apply the rotors and the drag itself (scene.xml). The model swarmsim flies leaves it
  out: it applies the rotors' and the drag's wrench itself, from the numbers of this file
  (docs/flight.md), and MuJoCo would otherwise compute every site's pose at every step.
-->
<mujoco model="quadrotor">
  <compiler autolimits="true" angle="radian"/>
  <option timestep="0.005" integrator="Euler" density="1.204" viscosity="1.81e-5"/>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="5 5 0.1" rgba="0.5 0.6 0.5 1"/>
    <!-- BEGIN drone body -->
    <body name="drone" pos="0 0 1">
      <freejoint name="drone_joint"/>
      <inertial pos="0 0 0" mass="1.325" diaginertia="0.0359 0.0247 0.0605"/>
      <geom name="drone_hull" type="box" size="0.27 0.31 0.04" contype="1" conaffinity="1"
            group="1" rgba="0.9 0.3 0.1 0.15"/>
      <!-- BEGIN drone rotors and drag -->
      <geom name="drone_drag" type="ellipsoid" size="0.16 0.16 0.06" contype="0" conaffinity="0"
            group="3" rgba="0 0 0 0" fluidshape="ellipsoid" fluidcoef="0.5 0.25 1.5 0 0"/>
      <site name="drone_fuselage" type="ellipsoid" size="0.16 0.04 0.02" group="1"
            rgba="0.15 0.15 0.15 1"/>
      <site name="drone_arm0" type="box" size="0.228 0.008 0.006" euler="0 0 0.9098" group="1"
            rgba="0.2 0.2 0.2 1"/>
      <site name="drone_arm1" type="box" size="0.228 0.008 0.006" euler="0 0 -0.9098" group="1"
            rgba="0.2 0.2 0.2 1"/>
      <site name="drone_rotor0" type="cylinder" pos="-0.14 -0.18 0.01" size="0.13 0.004"
            group="1" rgba="0.9 0.3 0.1 0.6"/>
      <site name="drone_rotor1" type="cylinder" pos="-0.14 0.18 0.01" size="0.13 0.004"
            group="1" rgba="0.9 0.3 0.1 0.6"/>
      <site name="drone_rotor2" type="cylinder" pos="0.14 0.18 0.01" size="0.13 0.004"
            group="1" rgba="0.2 0.5 0.9 0.6"/>
      <site name="drone_rotor3" type="cylinder" pos="0.14 -0.18 0.01" size="0.13 0.004"
            group="1" rgba="0.2 0.5 0.9 0.6"/>
      <!-- END drone rotors and drag -->
    </body>
    <!-- END drone body -->
  </worldbody>
  <actuator>
    <!-- BEGIN drone actuators -->
    <motor name="drone_thrust0" site="drone_rotor0" gear="0 0 1 0 0 -0.0201" ctrlrange="0 13"/>
    <motor name="drone_thrust1" site="drone_rotor1" gear="0 0 1 0 0 0.0201" ctrlrange="0 13"/>
    <motor name="drone_thrust2" site="drone_rotor2" gear="0 0 1 0 0 -0.0201" ctrlrange="0 13"/>
    <motor name="drone_thrust3" site="drone_rotor3" gear="0 0 1 0 0 0.0201" ctrlrange="0 13"/>
    <!-- END drone actuators -->
  </actuator>
</mujoco>
