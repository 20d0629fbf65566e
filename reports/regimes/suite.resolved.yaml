name: regimes_quick
description: "Clutter \xD7 report error and team size \xD7 target speed, 1 test draw\
  \ per cell, for the sweep, the classical pipeline and the shielded paper VDN policy."
scenarios:
- reports/regimes/draws/clutter/clutter-c00-110000.yaml
- reports/regimes/draws/team_size/team_size-c00-110000.yaml
- reports/regimes/draws/clutter/clutter-c01-110000.yaml
- reports/regimes/draws/team_size/team_size-c01-110000.yaml
- reports/regimes/draws/clutter/clutter-c02-110000.yaml
- reports/regimes/draws/team_size/team_size-c02-110000.yaml
- reports/regimes/draws/clutter/clutter-c03-110000.yaml
- reports/regimes/draws/team_size/team_size-c03-110000.yaml
- reports/regimes/draws/clutter/clutter-c04-110000.yaml
- reports/regimes/draws/team_size/team_size-c04-110000.yaml
- reports/regimes/draws/clutter/clutter-c05-110000.yaml
- reports/regimes/draws/team_size/team_size-c05-110000.yaml
- reports/regimes/draws/clutter/clutter-c06-110000.yaml
- reports/regimes/draws/team_size/team_size-c06-110000.yaml
- reports/regimes/draws/clutter/clutter-c07-110000.yaml
- reports/regimes/draws/team_size/team_size-c07-110000.yaml
- reports/regimes/draws/clutter/clutter-c08-110000.yaml
- reports/regimes/draws/team_size/team_size-c08-110000.yaml
- reports/regimes/draws/clutter/clutter-c09-110000.yaml
- reports/regimes/draws/team_size/team_size-c09-110000.yaml
- reports/regimes/draws/clutter/clutter-c10-110000.yaml
- reports/regimes/draws/team_size/team_size-c10-110000.yaml
- reports/regimes/draws/clutter/clutter-c11-110000.yaml
- reports/regimes/draws/team_size/team_size-c11-110000.yaml
- reports/regimes/draws/clutter/clutter-c12-110000.yaml
- reports/regimes/draws/team_size/team_size-c12-110000.yaml
- reports/regimes/draws/clutter/clutter-c13-110000.yaml
- reports/regimes/draws/team_size/team_size-c13-110000.yaml
- reports/regimes/draws/clutter/clutter-c14-110000.yaml
- reports/regimes/draws/team_size/team_size-c14-110000.yaml
- reports/regimes/draws/clutter/clutter-c15-110000.yaml
- reports/regimes/draws/team_size/team_size-c15-110000.yaml
families:
- family: scenarios/families/clutter.yaml
  draws: 1
  split: test
  start: 0
  sweep: true
- family: scenarios/families/team_size.yaml
  draws: 1
  split: test
  start: 0
  sweep: true
methods:
- name: sweep
- name: classical
- name: vdn-shield
  label: vdn-shield-paper
  checkpoint: reports/checkpoints/vdn_paper_seed0.pt
  scenarios:
  - reports/regimes/draws/clutter/clutter-c00-110000.yaml
  - reports/regimes/draws/clutter/clutter-c01-110000.yaml
  - reports/regimes/draws/clutter/clutter-c02-110000.yaml
  - reports/regimes/draws/clutter/clutter-c03-110000.yaml
  - reports/regimes/draws/clutter/clutter-c04-110000.yaml
  - reports/regimes/draws/team_size/team_size-c04-110000.yaml
  - reports/regimes/draws/clutter/clutter-c05-110000.yaml
  - reports/regimes/draws/team_size/team_size-c05-110000.yaml
  - reports/regimes/draws/clutter/clutter-c06-110000.yaml
  - reports/regimes/draws/team_size/team_size-c06-110000.yaml
  - reports/regimes/draws/clutter/clutter-c07-110000.yaml
  - reports/regimes/draws/team_size/team_size-c07-110000.yaml
  - reports/regimes/draws/clutter/clutter-c08-110000.yaml
  - reports/regimes/draws/clutter/clutter-c09-110000.yaml
  - reports/regimes/draws/clutter/clutter-c10-110000.yaml
  - reports/regimes/draws/clutter/clutter-c11-110000.yaml
  - reports/regimes/draws/clutter/clutter-c12-110000.yaml
  - reports/regimes/draws/clutter/clutter-c13-110000.yaml
  - reports/regimes/draws/clutter/clutter-c14-110000.yaml
  - reports/regimes/draws/clutter/clutter-c15-110000.yaml
seeds:
- 0
keep_logs: 0
