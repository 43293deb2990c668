# Water at rest in a tank 1 m wide, 0.5 m deep: p = rho g (H - y), 4.9 kPa at the bed.
name: hydrostatic_2d
dimension: 2
particles:
  dp: 0.02
  hdx: 1.3
physics:
  eos: {gamma: 7.0, c0_coefficient: 10.0}
  viscosity: {type: artificial, alpha: 0.1}
time:
  end: 4.5                # 20 sqrt(H/g)
  integrator: predictor_corrector
output:
  interval: 0.45
geometry:
  - {type: tank, min: [0.0, 0.0], max: [1.0, 0.7]}
  - {type: fluid_box, min: [0.0, 0.0], max: [1.0, 0.5]}
gauges:
  - {type: pressure, name: bed_pressure, position: [0.5, 0.05]}
  - {type: water_level, name: level, position: [0.5]}
reference:
  measure: hydrostatic_pressure
  gauge: bed_pressure
