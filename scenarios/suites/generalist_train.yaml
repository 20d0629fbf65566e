# The generalist on 30 draws of the mixed family's train split (the split it trained on),
# one episode each: the figure its held-out success (generalist_test.yaml) is compared with.
# Committed output: reports/generalist_train/.
name: generalist_train
description: The mixed-family generalist on 30 draws of the split it trained on.
scenarios: []
families:
  - {family: mixed, draws: 30, split: train}
methods:
  - {name: vdn, label: vdn-generalist,
     checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt}
  - {name: vdn-shield, label: vdn-shield-generalist,
     checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt}
seeds: 1
keep_logs: 0
