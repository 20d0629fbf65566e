name: generalist
description: One VDN policy trained over the mixed family, flown zero-shot (bare and
  shielded) on the nine shipped scenarios whose sensors it reads (not forest's 16
  beams), 10 seeds each.
scenarios:
- scenarios/paper.yaml
- scenarios/open_field.yaml
- scenarios/urban.yaml
- scenarios/swarm10.yaml
- scenarios/moving_targets.yaml
- scenarios/threat_heavy.yaml
- scenarios/uncertain_reports.yaml
- scenarios/narrow_gap.yaml
- scenarios/tiny.yaml
families: []
methods:
- name: vdn
  label: vdn-generalist
  checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt
- name: vdn-shield
  label: vdn-shield-generalist
  checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt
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
