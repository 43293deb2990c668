# Water at rest in a 3D tank 0.4 m x 0.2 m, 0.2 m deep: the 2D case's check in three dimensions.
name: hydrostatic_3d
dimension: 3
particles:
  dp: 0.02
time:
  end: 2.8                # 20 sqrt(H/g)
output:
  interval: 0.7
geometry:
  - {type: tank, min: [0.0, 0.0, 0.0], max: [0.4, 0.2, 0.3]}
  - {type: fluid_box, min: [0.0, 0.0, 0.0], max: [0.4, 0.2, 0.2]}
gauges:
  - {type: pressure, name: bed_pressure, position: [0.2, 0.1, 0.02]}
  - {type: water_level, name: level, position: [0.2, 0.1]}
