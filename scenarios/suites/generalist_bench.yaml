# Training over a family inside a suite: one VDN run over the mixed family (train split,
# selected on validation), its policy flown on every scenario below; the budget here is a
# quick one. The committed generalist (reports/checkpoints/vdn_generalist_mixed_seed0.pt)
# was trained with `recon train --family mixed` (docs/learning.md).
name: generalist_bench
description: One VDN run trained over the mixed family and flown on three shipped scenarios.
scenarios: [paper, open_field, tiny]
methods:
  - classical
  - name: vdn
    label: vdn-generalist
    train:
      episodes: 200
      family: mixed
      options: {preset: fast, network: deepsets, agent_id_input: false}
seeds: 5
keep_logs: 0
