name: robustness
description: The paper scenario in 0-6 m/s crosswind with turbulence, with a UAV failure
  and with noisy sensing, for the scripted sweep, the classical pipeline, the shipped
  VDN, QMIX and IDQN policies and the two hybrids on the VDN policy, and the shipped
  MAPPO policy bare and inside the safety filter.
scenarios:
- scenarios/robustness/paper_wind0.yaml
- scenarios/robustness/paper_wind2.yaml
- scenarios/robustness/paper_wind4.yaml
- scenarios/robustness/paper_wind6.yaml
- scenarios/robustness/paper_failure.yaml
- scenarios/robustness/paper_noisy.yaml
families: []
methods:
- name: sweep
- name: classical
- name: vdn
  label: vdn-paper
  checkpoint: reports/checkpoints/vdn_paper_seed0.pt
- name: qmix
  label: qmix-paper
  checkpoint: reports/checkpoints/qmix_paper_seed0.pt
- name: idqn
  label: idqn-paper
  checkpoint: reports/checkpoints/idqn_paper_seed0.pt
- name: vdn-shield
  label: vdn-shield-paper
  checkpoint: reports/checkpoints/vdn_paper_seed0.pt
- name: assign-vdn
  label: assign-vdn-paper
  checkpoint: reports/checkpoints/vdn_paper_seed0.pt
- name: mappo
  label: mappo-paper
  checkpoint: reports/checkpoints/mappo_paper_seed0.pt
- name: mappo-shield
  label: mappo-shield-paper
  checkpoint: reports/checkpoints/mappo_paper_seed0.pt
seeds:
- 0
- 1
- 2
- 3
- 4
- 5
- 6
- 7
- 8
- 9
keep_logs: 1
axis:
  label: mean crosswind (m/s)
  points:
    paper_wind0: 0.0
    paper_wind2: 2.0
    paper_wind4: 4.0
    paper_wind6: 6.0
