# A solitary wave made by Goring's (1978) piston motion (reference sec. 3.11; parsph.motion.solitary):
# H = 0.04 m on d = 0.2 m (H/d = 0.2), c = sqrt(g (d + H)) = 1.534 m/s, stroke sqrt(16 H d / 3) =
# 0.207 m over 2.7 s.  Water-level gauges 10 d and 15 d in front of the paddle's face (x = 0.03 m)
# measure its height and, from the crest's travel time between them, its speed:
# `python tools/solitary_wave.py` compares both with theory.  mDBC walls; dp = 0.01 m (H/dp = 4):
# about 8 000 particles for 4 s.
name: solitary_flume_2d
dimension: 2
particles: {dp: 0.01, hdx: 1.5}
physics:
  kernel: wendland_c2
  eos: {gamma: 7.0, c0_coefficient: 10.0}
  viscosity: {type: artificial, alpha: 0.01}
  density_diffusion: {type: fourtakas, delta: 0.1}
  boundary: {layout: mdbc}
time: {end: 4.0, integrator: symplectic}
output: {interval: 0.2, gauge_interval: 0.005}
geometry:
  - {type: tank, min: [-0.1, 0.0], max: [4.0, 0.4]}
  - {type: wall, min: [0.0, 0.0], max: [0.03, 0.4], body: paddle}
  - {type: fluid_box, min: [0.0, 0.0], max: [4.0, 0.2]}
motions:
  - {type: wavemaker, body: paddle, paddle: piston, waves: solitary, height: 0.04}
gauges:
  - {type: water_level, name: x10d, position: [2.03]}
  - {type: water_level, name: x15d, position: [3.03]}
