<!-- The 001 cart-pole (eq. 3.1, Table 3.1; plants/cartpole.cpp, cartpole_ode.yaml) as an MJCF
     model for `plant: {type: mujoco, model: cartpole.xml}` (cartpole_mujoco.yaml).

     The 001 model takes the cart's ACCELERATION as input (a motor loop makes the cart track
     it), so the cart's mass and the pendulum's reaction on the cart do not appear. MuJoCo has
     no acceleration actuator; here the cart is massive (M = 1e12 kg minus the pendulum) and the
     actuator's gear is the total mass M + m = 1e12, so the force gear * u accelerates the cart
     at u up to the pendulum's reaction m a (cos(theta) theta'' - sin(theta) theta'^2) / 1e12,
     about 1e-12 of u. The difference to the ode cart-pole scales as 1 / M (measured with
     M = 1e4 ... 1e14: theta differs by 1.2e-3, 1.2e-7, 1.2e-11 rad at 1e4, 1e8, 1e12) and
     MuJoCo's double arithmetic stays exact enough at 1e12 (tests/test_mujoco_plant.cpp).

     Frictionless slider; the hinge has the 001 viscous friction d = 0.005 N m s as MuJoCo
     joint damping. RK4 at 1e-4 s (200 steps per 20 ms control period); no contacts. -->
<mujoco model="cartpole_001">
  <compiler angle="radian"/>
  <option timestep="1e-4" integrator="RK4" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>
  <worldbody>
    <body name="cart" pos="0 0 0">
      <joint name="slider" type="slide" axis="1 0 0" damping="0"/>
      <!-- M: the cart; 1e12 - 0.3553 so that cart and pendulum weigh 1e12 kg together. -->
      <inertial pos="0 0 0" mass="999999999999.6447" diaginertia="1 1 1"/>
      <geom type="box" size="0.1 0.05 0.03" contype="0" conaffinity="0"/>
      <body name="pole" pos="0 0 0">
        <!-- Axis -y: theta > 0 tilts the pole towards -x, as in eq. (3.1), where a positive
             cart acceleration raises theta. theta = 0 is upright. -->
        <joint name="hinge" type="hinge" axis="0 -1 0" damping="0.005"/>
        <!-- m = 0.3553 kg, centre of mass a = 0.42 m from the hinge, J = 0.03614 kg m^2 about
             it (Table 3.1). -->
        <inertial pos="0 0 0.42" mass="0.3553" diaginertia="0.03614 0.03614 0.03614"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.84" size="0.01" contype="0" conaffinity="0"/>
        <site name="tip" pos="0 0 0.84"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <!-- u: the cart acceleration [m/s^2], force = 1e12 kg * u, |u| <= u_max = 10. -->
    <general name="u" joint="slider" gear="1e12" ctrllimited="true" ctrlrange="-10 10"/>
  </actuator>
  <sensor>
    <framepos name="tip" objtype="site" objname="tip"/>
  </sensor>
</mujoco>
