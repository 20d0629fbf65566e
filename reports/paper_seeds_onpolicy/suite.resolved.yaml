name: paper_seeds_onpolicy
description: 'The paper scenario: MAPPO and IPPO on training seeds 0-4 (2000 episodes,
  paper preset), bare and shielded, beside VDN''s five runs and the classical pipeline,
  10 harness seeds per run.'
scenarios:
- scenarios/paper.yaml
families: []
methods:
- name: classical
- name: vdn
  train:
    episodes: 2000
    seed: 0
    seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
    options: {}
- name: mappo
  train:
    episodes: 2000
    seed: 0
    seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
    options: {}
- name: mappo-shield
  train:
    episodes: 2000
    seed: 0
    seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
    options: {}
- name: ippo
  train:
    episodes: 2000
    seed: 0
    seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
    options: {}
- name: ippo-shield
  train:
    episodes: 2000
    seed: 0
    seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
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
