# Wind. The paper's world and targets as written (the layout is fixed, so only the air
# changes) in a mean wind of 0-8 m/s blowing in any direction (cruise is 5 m/s: from 5 m/s
# on, a UAV cannot make headway against it), with Dryden turbulence of W20 0-6 m/s on top.
# It asks where the learners, trained in calm air, stop flying the paper's task, and where
# the pipeline's MPC stops absorbing the wind: the robustness suite's four crosswinds, as a
# continuum over speed and direction.
name: wind
description: The paper's world in 0-8 m/s of mean wind from any direction, with turbulence.
base: paper
splits: {train: [0, 100000], validation: [100000, 110000], test: [110000, 120000]}
parameters:
  wind_speed: {uniform: [0.0, 8.0]}
  wind_direction_deg: {uniform: [0.0, 360.0]}
  turbulence_w20: {uniform: [0.0, 6.0]}
sweep:
  wind_speed: [0.0, 2.0, 4.0, 6.0]
  turbulence_w20: [0.0, 2.0, 4.0, 6.0]
