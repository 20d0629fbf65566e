name: paper_seeds_onpolicy
description: 'The paper scenario: MAPPO on training seeds 2-4 (800 episodes, paper
  preset), bare and shielded, 10 harness seeds per run.'
scenarios:
- scenarios/paper.yaml
families: []
methods:
- name: mappo
  train:
    episodes: 800
    seed: 0
    seeds:
    - 2
    - 3
    - 4
    options: {}
- name: mappo-shield
  train:
    episodes: 800
    seed: 0
    seeds:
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
