name: generalist_train
description: The mixed-family generalist on 30 draws of the split it trained on.
scenarios:
- reports/generalist_train/draws/mixed/mixed-00000.yaml
- reports/generalist_train/draws/mixed/mixed-00001.yaml
- reports/generalist_train/draws/mixed/mixed-00002.yaml
- reports/generalist_train/draws/mixed/mixed-00003.yaml
- reports/generalist_train/draws/mixed/mixed-00004.yaml
- reports/generalist_train/draws/mixed/mixed-00005.yaml
- reports/generalist_train/draws/mixed/mixed-00006.yaml
- reports/generalist_train/draws/mixed/mixed-00007.yaml
- reports/generalist_train/draws/mixed/mixed-00008.yaml
- reports/generalist_train/draws/mixed/mixed-00009.yaml
- reports/generalist_train/draws/mixed/mixed-00010.yaml
- reports/generalist_train/draws/mixed/mixed-00011.yaml
- reports/generalist_train/draws/mixed/mixed-00012.yaml
- reports/generalist_train/draws/mixed/mixed-00013.yaml
- reports/generalist_train/draws/mixed/mixed-00014.yaml
- reports/generalist_train/draws/mixed/mixed-00015.yaml
- reports/generalist_train/draws/mixed/mixed-00016.yaml
- reports/generalist_train/draws/mixed/mixed-00017.yaml
- reports/generalist_train/draws/mixed/mixed-00018.yaml
- reports/generalist_train/draws/mixed/mixed-00019.yaml
- reports/generalist_train/draws/mixed/mixed-00020.yaml
- reports/generalist_train/draws/mixed/mixed-00021.yaml
- reports/generalist_train/draws/mixed/mixed-00022.yaml
- reports/generalist_train/draws/mixed/mixed-00023.yaml
- reports/generalist_train/draws/mixed/mixed-00024.yaml
- reports/generalist_train/draws/mixed/mixed-00025.yaml
- reports/generalist_train/draws/mixed/mixed-00026.yaml
- reports/generalist_train/draws/mixed/mixed-00027.yaml
- reports/generalist_train/draws/mixed/mixed-00028.yaml
- reports/generalist_train/draws/mixed/mixed-00029.yaml
families:
- family: scenarios/families/mixed.yaml
  draws: 30
  split: train
  start: 0
  sweep: true
methods:
- name: vdn
  label: vdn-generalist
  checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt
- name: vdn-shield
  label: vdn-shield-generalist
  checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt
seeds:
- 0
keep_logs: 0
