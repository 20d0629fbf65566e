"""Statistics across scenarios: normalised scores, aggregates, verdicts, marl-eval export.

The protocol is that of Agarwal et al. 2021, "Deep Reinforcement Learning at the Edge of
the Statistical Precipice" (NeurIPS; the ``rliable`` package): per-run normalised scores,
their interquartile mean over tasks with stratified-bootstrap intervals, the probability
of improvement between methods and performance profiles; and the cooperative-MARL
evaluation protocol of Gorsane et al. 2022, "Towards a Standardised Performance
Evaluation Protocol for Cooperative MARL" (NeurIPS; the ``marl-eval`` package), whose JSON
layout :mod:`toolkit.eval.stats.marl_eval` writes. Both are implemented here on
:func:`scipy.stats.bootstrap` (neither package installs with this project's pins).

In this project a *task* is a scenario and a *run* is one training run (scenario, method,
training seed), scored by its mean over the suite's episode seeds; a method the suite did
not train is one run per scenario (:mod:`~toolkit.eval.stats.runs`).

- :mod:`~toolkit.eval.stats.runs`: runs and their values, censored times, costs among
  successful episodes.
- :mod:`~toolkit.eval.stats.scores`: floor/ceiling normalisation per scenario and metric.
- :mod:`~toolkit.eval.stats.aggregate`: IQM, probability of improvement, performance
  profiles and their stratified-bootstrap intervals (plain arrays in, numbers out).
- :mod:`~toolkit.eval.stats.verdict`: per-scenario best method, runner-up, difference.
- :mod:`~toolkit.eval.stats.spread`: which methods rest on one run; the seed-spread table.
- :mod:`~toolkit.eval.stats.efficiency`: sample-efficiency curves from ``eval.csv``.
- :mod:`~toolkit.eval.stats.marl_eval`: ``marl_eval.json`` and ``marl_eval_curves.json``.
- :mod:`~toolkit.eval.stats.section`: the report's statistics section and its files.
"""
