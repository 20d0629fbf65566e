# The generalist on held-out worlds: 30 draws of the mixed family's test split (never drawn
# in training, and never used to select the policy, which was chosen on validation), and
# 10 test draws of the team_size family (2-10 UAVs, so teams outside the 2-6 trained on),
# one episode each, against the sweep and the classical pipeline, which need no training.
# generalist_train.yaml flies the same policy on 30 draws of the train split.
# Committed output: reports/generalist_test/.
name: generalist_test
description: >-
  The mixed-family generalist, the sweep and the pipeline on 30 held-out mixed draws and
  10 team_size draws (2-10 UAVs).
scenarios: []
families:
  - {family: mixed, draws: 30, split: test}
  - {family: team_size, draws: 10, split: test, sweep: false}
methods:
  - sweep
  - classical
  - {name: vdn, label: vdn-generalist,
     checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt}
  - {name: vdn-shield, label: vdn-shield-generalist,
     checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt}
seeds: 1
keep_logs: 0
