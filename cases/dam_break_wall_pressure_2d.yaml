# Buchner's (2002) dam break against a wall: a column H = 0.6 m high and 2H wide at the left end
# of a tank 5.366H long (3.22 m, in whole dp); the pressure on the far wall at 0.2H against his
# measurements (p/(rho g H) against t sqrt(g/H), ../shared/data/buchner2002_p_2d_dambreak_pysph.csv).
# The gauges lie ON the far wall (x = 3.22 m): they read the pressure the fluid exerts there
# (parsph.gauges.on_walls), with any boundary layout.  mDBC walls (English et al. 2021) with
# Wendland C2, delta-SPH and low artificial viscosity, the set DualSPHysics users take for loads.
# dp = H/60: 7 200 fluid particles, to T = t sqrt(g/H) = 7 (1.73 s).
name: dam_break_wall_pressure_2d
dimension: 2
particles: {dp: 0.01, hdx: 1.5}
physics:
  kernel: wendland_c2
  eos: {gamma: 7.0, c0_coefficient: 20.0}
  viscosity: {type: artificial, alpha: 0.02}
  density_diffusion: {type: fourtakas, delta: 0.1}
  boundary: {layout: mdbc, layers: 3}
time: {end: 1.7293, integrator: symplectic}
output: {interval: 0.1, gauge_interval: 0.001}
geometry:
  - {type: tank, min: [0.0, 0.0], max: [3.22, 1.2]}
  - {type: fluid_box, min: [0.0, 0.0], max: [1.2, 0.6]}
gauges:
  - {type: pressure, name: wall_0_1H, position: [3.22, 0.06]}
  - {type: pressure, name: wall_0_2H, position: [3.22, 0.12]}
  - {type: pressure, name: wall_0_27H, position: [3.22, 0.162]}
  - {type: front, name: front}
