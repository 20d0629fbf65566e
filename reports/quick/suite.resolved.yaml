name: quick
description: "Quick suite: the tiny test world, the paper's scenario and the threat-heavy\
  \ scenario \xD7 the scripted sweep, the classical pipeline (assign \u2192 plan \u2192\
  \ track), VDN and QMIX trained for 200 episodes on each scenario, and the shipped\
  \ VDN policy trained for 2000 episodes on the paper scenario."
scenarios:
- scenarios/tiny.yaml
- scenarios/paper.yaml
- scenarios/threat_heavy.yaml
methods:
- name: sweep
- name: classical
- name: vdn
  train:
    episodes: 200
    seed: 0
    options:
      preset: fast
- name: qmix
  train:
    episodes: 200
    seed: 0
    options:
      preset: fast
- name: vdn
  label: vdn-2000
  checkpoint: reports/checkpoints/vdn_paper_seed0.pt
  scenarios:
  - scenarios/paper.yaml
seeds:
- 0
- 1
- 2
- 3
- 4
keep_logs: 1
