"""``recon perf`` provider: drawing worlds from a family (:mod:`toolkit.families`).

The 30-tree cells of the shipped clutter family (its sweep's ``obstacle_count: 30`` row,
the paper's 40 m arena) are drawn ``DRAWS`` times, indices 0..DRAWS-1, each a whole draw:
parameters, placement, the scenario checks, the reachability search and any rejected tries.
Timed in the thread's CPU time (on a loaded machine wall time also counts other processes).

* ``family_draws_per_s`` [target ≥ 20 per second on one core]: valid draws per CPU second;
* ``family_rejection_rate``: share of tries rejected over those draws.
"""

from __future__ import annotations

import time

from toolkit.perf import Figure

#: Draws timed.
DRAWS = 40


def measure() -> list[Figure]:
    """Time whole draws of a 30-obstacle family."""
    from toolkit.families import DrawStats, draw, load_family

    fam = load_family("clutter")
    cells = [k for k, c in enumerate(fam.model.cells) if c.get("obstacle_count") == 30]
    draw(fam, 0, cells[0])  # compile the kernels before timing
    stats = DrawStats()
    start = time.thread_time()
    for i in range(DRAWS):
        stats.add(draw(fam, i, cells[i % len(cells)]))
    cpu = time.thread_time() - start
    how = (f"{DRAWS} draws of the clutter family's 30-tree cells (40 m arena, 3 UAVs, 2 "
           "targets), each with its scenario checks and reachability search, CPU time of "
           "one thread")
    return [
        Figure("family_draws_per_s", DRAWS / cpu, "draws/s", how + " [target >= 20]"),
        Figure("family_rejection_rate", stats.rejection_rate, "share", how),
    ]
