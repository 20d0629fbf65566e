# The full suite: every shipped scenario, every method, 10 seeds. Learned methods are trained
# per scenario at a paper-like budget first (hours on a 2-core machine: run it on more cores,
# e.g. `recon bench --suite scenarios/suites/full.yaml --out runs/full --backend ray`).
name: full
description: >-
  Full suite: the paper's scenario and nine others (open field, forest, urban, 10-UAV swarm,
  moving targets, heavy threats, uncertain reports, a narrow gap, the tiny world) × the
  scripted sweep, the classical pipeline, the three value-decomposition learners, MAPPO and
  the three hybrids (VDN and MAPPO inside the safety filter; VDN flying the exact
  allocation).
scenarios:
  - paper
  - open_field
  - forest
  - urban
  - swarm10
  - moving_targets
  - threat_heavy
  - uncertain_reports
  - narrow_gap
  - tiny
methods:
  - sweep
  - classical
  - {name: vdn, train: {episodes: 2000, seed: 0}}
  - {name: qmix, train: {episodes: 2000, seed: 0}}
  - {name: idqn, train: {episodes: 2000, seed: 0}}
  - {name: mappo, train: {episodes: 2000, seed: 0}}
  # Hybrids (docs/hybrids.md): vdn-shield's hook trains the bare learner, so with vdn's
  # budget and seed it shares vdn's training run (mappo-shield mappo's); assign-vdn trains
  # with the allocation in the loop, a run of its own.
  - {name: vdn-shield, train: {episodes: 2000, seed: 0}}
  - {name: assign-vdn, train: {episodes: 2000, seed: 0}}
  - {name: mappo-shield, train: {episodes: 2000, seed: 0}}
seeds: 10
keep_logs: 1
