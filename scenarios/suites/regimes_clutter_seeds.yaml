# The clutter regime map with a learner trained on the family itself, on five training seeds:
# VDN over the clutter family's train split (1500 episodes a run, the paper preset, its
# policy chosen on the validation split), flown inside the safety filter on the same 10
# held-out test draws per cell as scenarios/suites/regimes.yaml, beside the classical
# pipeline. The map pools the five runs per draw (a cell's success is the mean over runs;
# its interval and the winner's pairing resample draws). Committed output:
# reports/regimes_clutter_seeds/.
name: regimes_clutter_seeds
description: >-
  Clutter × report error, 10 test draws per cell, for the classical pipeline and VDN trained
  over the clutter family on five seeds, shielded.
families:
  - {family: clutter, draws: 10, split: test}
methods:
  - classical
  - name: vdn-shield
    label: vdn-shield-clutter
    train: {episodes: 1500, family: clutter, seeds: [0, 1, 2, 3, 4], options: {preset: paper}}
seeds: 1
keep_logs: 0
