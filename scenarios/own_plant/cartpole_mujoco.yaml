# The 001 cart-pole (eq. 3.1, Table 3.1) as a MuJoCo model file: cartpole.xml beside this file
# (frictionless slider, hinge with the 001 viscous friction, a massive cart whose actuator
# makes the input the cart acceleration). The task is cartpole_ode.yaml's: balance upright and
# drive the cart to a random target xd. States are MuJoCo's (slider, hinge, dslider, dhinge and
# the solver's warm starts); tests/test_mujoco_plant.cpp checks the model against the ode
# cart-pole over 2 s.
name: cartpole-mujoco-balance
description: The 001 cart-pole as an MJCF model; balance and positioning, 001 eq. (3.6)
plant:
  type: mujoco
  model: cartpole.xml  # relative to this file; the resolved config stores it absolute
  bodies: [pole]       # outputs pole_x, pole_y, pole_z (the hinge); tip_0..2 is a sensor
  dt: 0.02             # control period; the physics step is the model's (1e-4 s)
env:
  max_steps: 500
  init:
    slider: 0
    dslider: 0
    hinge: uniform(-0.05, 0.05)
    dhinge: 0
  goals:
    xd: uniform(-0.5, 0.5)
  observe: [slider, dslider, cos(hinge), sin(hinge), dhinge, xd]
  terminate_if: [abs(slider) > 0.65, abs(hinge) > pi/4]
  success_if: abs(slider - xd) < 0.05 && abs(hinge) < 0.1
  error: abs(slider - xd)
reward:
  term: exponential
  error: slider - xd
  scale: 1
  argument: linear
