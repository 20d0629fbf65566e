# Robustness of every method on the paper scenario: a crosswind of 0, 2, 4 and 6 m/s with
# Dryden turbulence (cruise is 5 m/s), a UAV failure, and noisy sensing, all with ground
# effect and downwash. The wind levels form the report's disturbance axis (degradation
# curves of success, time to all detected and energy, one line per method). The learned
# policies are the shipped paper checkpoints (VDN, QMIX, IDQN: 2000 episodes, paper preset,
# seed 0), trained in calm air; the hybrids fly the VDN checkpoint (inside the safety filter;
# on the exact allocation); MAPPO's is training seed 0 of reports/paper_seeds_onpolicy (2000
# episodes, paper preset), flown bare and inside the filter. Committed output:
# reports/robustness/.
name: robustness
description: >-
  The paper scenario in 0-6 m/s crosswind with turbulence, with a UAV failure and with noisy
  sensing, for the scripted sweep, the classical pipeline, the shipped VDN, QMIX and IDQN
  policies and the two hybrids on the VDN policy, and the shipped MAPPO policy bare and
  inside the safety filter.
scenarios:
  - ../robustness/paper_wind0.yaml
  - ../robustness/paper_wind2.yaml
  - ../robustness/paper_wind4.yaml
  - ../robustness/paper_wind6.yaml
  - ../robustness/paper_failure.yaml
  - ../robustness/paper_noisy.yaml
methods:
  - sweep
  - classical
  - {name: vdn, label: vdn-paper, checkpoint: reports/checkpoints/vdn_paper_seed0.pt}
  - {name: qmix, label: qmix-paper, checkpoint: reports/checkpoints/qmix_paper_seed0.pt}
  - {name: idqn, label: idqn-paper, checkpoint: reports/checkpoints/idqn_paper_seed0.pt}
  - {name: vdn-shield, label: vdn-shield-paper, checkpoint: reports/checkpoints/vdn_paper_seed0.pt}
  - {name: assign-vdn, label: assign-vdn-paper, checkpoint: reports/checkpoints/vdn_paper_seed0.pt}
  - {name: mappo, label: mappo-paper, checkpoint: reports/checkpoints/mappo_paper_seed0.pt}
  - {name: mappo-shield, label: mappo-shield-paper,
     checkpoint: reports/checkpoints/mappo_paper_seed0.pt}
seeds: 10
keep_logs: 1
axis:
  label: mean crosswind (m/s)
  points: {paper_wind0: 0, paper_wind2: 2, paper_wind4: 4, paper_wind6: 6}
