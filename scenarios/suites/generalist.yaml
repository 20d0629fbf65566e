# The generalist, zero-shot on the ten shipped scenarios: one VDN policy (Deep Sets over
# the entity observation) trained once over the `mixed` family (docs/learning.md,
# "One policy for a family of worlds"), flown bare and inside the safety filter on worlds
# it never trained on, 10 harness seeds each. The specialists (one training run per
# scenario) and the pipeline on the same seeds are reports/full's rows. swarm10's 10 UAVs
# and 8 targets lie outside the family's 2-6 UAVs and 1-4 targets. forest is left out: its
# UAVs carry 16 range beams, the family's (the paper airframe's) 8, so the policy cannot
# read its observation (the checkpoint refuses it, naming the beams).
# Committed output: reports/generalist/.
name: generalist
description: >-
  One VDN policy trained over the mixed family, flown zero-shot (bare and shielded) on the
  nine shipped scenarios whose sensors it reads (not forest's 16 beams), 10 seeds each.
scenarios:
  - paper
  - open_field
  - urban
  - swarm10
  - moving_targets
  - threat_heavy
  - uncertain_reports
  - narrow_gap
  - tiny
methods:
  - {name: vdn, label: vdn-generalist,
     checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt}
  - {name: vdn-shield, label: vdn-shield-generalist,
     checkpoint: reports/checkpoints/vdn_generalist_mixed_seed0.pt}
seeds: 10
keep_logs: 1
