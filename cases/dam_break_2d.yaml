# Martin & Moyce (1952) dam break, n^2 = 2: a water column a wide and 2a high (a = 2.25 in)
# against the left wall of a tank whose floor is 10a long, walls 3a high.
# Dimensionless time T = t sqrt(2g/a); the run ends at T = 6 (t = 0.3238 s).
name: dam_break_2d
dimension: 2
particles:
  dp: 0.00142875          # a/40
  hdx: 1.3
  rho0: 1000.0
physics:
  kernel: cubic
  momentum: eq84
  continuity: eq75
  # c0 = 20 sqrt(g 2a): ten times the largest expected speed 2 sqrt(g 2a) (reference sec. 3.4).
  eos: {gamma: 7.0, c0_coefficient: 20.0}
  viscosity: {type: artificial, alpha: 0.1}
  reinit: {method: mls, every: 40}
  boundary: {layout: lattice, layers: 3}
time:
  end: 0.3238246
  integrator: predictor_corrector
  cfl: 0.2
output:
  interval: 0.0161912     # 20 snapshots
geometry:
  - {type: tank, min: [0.0, 0.0], max: [0.5715, 0.17145]}
  - {type: fluid_box, min: [0.0, 0.0], max: [0.05715, 0.1143]}
gauges:
  - {type: front, name: front}
# Reference data for tools/accuracy_cost.py: the front's arrival times against two digitisations
# of Martin & Moyce's n^2 = 2 measurements (cases/data/, sources in their '#' lines).
reference:
  measure: front_arrival
  gauge: front
  data: [data/mm1952_front_n2_2_a2.25in_pysph.csv, data/mm1952_front_n2_2_lethe.csv]
  length: 0.05715
