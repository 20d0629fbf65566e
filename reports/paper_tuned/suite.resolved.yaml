name: compare-paper_tuned
description: ''
scenarios:
- scenarios/paper_tuned.yaml
methods:
- name: vdn
  arg: reports/checkpoints/vdn_paper_tuned_seed0.pt
- name: classical
- name: sweep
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
