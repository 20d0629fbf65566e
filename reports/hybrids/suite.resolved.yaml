name: hybrids
description: 'The paper scenario with a crossing fixed split: the classical pipeline,
  VDN on the split, VDN in the safety filter and VDN on the exact allocation (trained
  with it in the loop).'
scenarios:
- scenarios/hybrids/paper_crossing.yaml
methods:
- name: sweep
- name: classical
- name: vdn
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
