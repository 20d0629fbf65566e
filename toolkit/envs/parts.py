"""The parts of an observation vector: the sizes Eq. 22 gives them and how they lay out.

Both observation forms (Eq. 22's flat vector, :mod:`toolkit.envs.observation`, and the
entity sets, :mod:`toolkit.envs.entities`) start with the UAV's own parts and place every
part right after the one before, so both take their sizes and their slices from here.
"""

from __future__ import annotations

from collections.abc import Iterable

OWN_PARTS: tuple[tuple[str, int], ...] = (
    ("own_pos", 3), ("own_vel", 3), ("own_att", 3), ("own_rate", 3),
)
"""The UAV's own parts, in order, with their sizes (position, velocity, attitude, rates)."""
OWN_SIZE = sum(size for _, size in OWN_PARTS)
"""Length of a UAV's own part (position, velocity, attitude, body rates)."""
TEAMMATE_SIZE = 7
"""Length of one teammate's part (relative position, relative velocity, alive)."""
TARGET_SIZE = 4
"""Length of one target's part (vector to its report, detected flag)."""
STATE_UAV_SIZE = OWN_SIZE + 2
"""Length of one UAV's slot in the global state (own parts, alive flag, task flag)."""
STATE_TARGET_SIZE = 7
"""Length of one target's slot in the global state (true position, report, detected)."""


def lay_out(sizes: Iterable[tuple[str, int]]) -> tuple[dict[str, slice], int]:
    """The slice of every named part when the parts follow one another in the given order,
    and the length of the whole vector."""
    layout: dict[str, slice] = {}
    start = 0
    for name, size in sizes:
        layout[name] = slice(start, start + size)
        start += size
    return layout, start
