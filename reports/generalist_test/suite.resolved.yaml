name: generalist_test
description: The mixed-family generalist, the sweep and the pipeline on 30 held-out
  mixed draws and 10 team_size draws (2-10 UAVs).
scenarios:
- reports/generalist_test/draws/mixed/mixed-110000.yaml
- reports/generalist_test/draws/team_size/team_size-110000.yaml
- reports/generalist_test/draws/mixed/mixed-110001.yaml
- reports/generalist_test/draws/team_size/team_size-110001.yaml
- reports/generalist_test/draws/mixed/mixed-110002.yaml
- reports/generalist_test/draws/team_size/team_size-110002.yaml
- reports/generalist_test/draws/mixed/mixed-110003.yaml
- reports/generalist_test/draws/team_size/team_size-110003.yaml
- reports/generalist_test/draws/mixed/mixed-110004.yaml
- reports/generalist_test/draws/team_size/team_size-110004.yaml
- reports/generalist_test/draws/mixed/mixed-110005.yaml
- reports/generalist_test/draws/team_size/team_size-110005.yaml
- reports/generalist_test/draws/mixed/mixed-110006.yaml
- reports/generalist_test/draws/team_size/team_size-110006.yaml
- reports/generalist_test/draws/mixed/mixed-110007.yaml
- reports/generalist_test/draws/team_size/team_size-110007.yaml
- reports/generalist_test/draws/mixed/mixed-110008.yaml
- reports/generalist_test/draws/team_size/team_size-110008.yaml
- reports/generalist_test/draws/mixed/mixed-110009.yaml
- reports/generalist_test/draws/team_size/team_size-110009.yaml
- reports/generalist_test/draws/mixed/mixed-110010.yaml
- reports/generalist_test/draws/mixed/mixed-110011.yaml
- reports/generalist_test/draws/mixed/mixed-110012.yaml
- reports/generalist_test/draws/mixed/mixed-110013.yaml
- reports/generalist_test/draws/mixed/mixed-110014.yaml
- reports/generalist_test/draws/mixed/mixed-110015.yaml
- reports/generalist_test/draws/mixed/mixed-110016.yaml
- reports/generalist_test/draws/mixed/mixed-110017.yaml
- reports/generalist_test/draws/mixed/mixed-110018.yaml
- reports/generalist_test/draws/mixed/mixed-110019.yaml
- reports/generalist_test/draws/mixed/mixed-110020.yaml
- reports/generalist_test/draws/mixed/mixed-110021.yaml
- reports/generalist_test/draws/mixed/mixed-110022.yaml
- reports/generalist_test/draws/mixed/mixed-110023.yaml
- reports/generalist_test/draws/mixed/mixed-110024.yaml
- reports/generalist_test/draws/mixed/mixed-110025.yaml
- reports/generalist_test/draws/mixed/mixed-110026.yaml
- reports/generalist_test/draws/mixed/mixed-110027.yaml
- reports/generalist_test/draws/mixed/mixed-110028.yaml
- reports/generalist_test/draws/mixed/mixed-110029.yaml
families:
- family: scenarios/families/mixed.yaml
  draws: 30
  split: test
  start: 0
  sweep: true
- family: scenarios/families/team_size.yaml
  draws: 10
  split: test
  start: 0
  sweep: false
methods:
- name: sweep
- name: classical
- name: vdn
  label: vdn-generalist
  checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt
- name: vdn-shield
  label: vdn-shield-generalist
  checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt
seeds:
- 0
keep_logs: 0
