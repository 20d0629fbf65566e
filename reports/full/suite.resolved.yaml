name: full
description: "Full suite: the paper's scenario and nine others (open field, forest,\
  \ urban, 10-UAV swarm, moving targets, heavy threats, uncertain reports, a narrow\
  \ gap, the tiny world) \xD7 the scripted sweep, the classical pipeline, the three\
  \ value-decomposition learners, MAPPO and the three hybrids (VDN and MAPPO inside\
  \ the safety filter; VDN flying the exact allocation)."
scenarios:
- scenarios/paper.yaml
- scenarios/open_field.yaml
- scenarios/forest.yaml
- scenarios/urban.yaml
- scenarios/swarm10.yaml
- scenarios/moving_targets.yaml
- scenarios/threat_heavy.yaml
- scenarios/uncertain_reports.yaml
- scenarios/narrow_gap.yaml
- scenarios/tiny.yaml
families: []
methods:
- name: sweep
- name: classical
- name: vdn
  train:
    episodes: 2000
    seed: 0
    options: {}
- name: qmix
  train:
    episodes: 2000
    seed: 0
    options: {}
- name: idqn
  train:
    episodes: 2000
    seed: 0
    options: {}
- name: mappo
  train:
    episodes: 2000
    seed: 0
    options: {}
- name: vdn-shield
  train:
    episodes: 2000
    seed: 0
    options: {}
- name: assign-vdn
  train:
    episodes: 2000
    seed: 0
    options: {}
- name: mappo-shield
  train:
    episodes: 2000
    seed: 0
    options: {}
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
