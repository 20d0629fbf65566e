"""What a user may name things with: method labels and scenario names (they become file
names and CSV cells), and seeds (they reach every random generator).

A label is data, never a path: it starts with a letter or digit and holds only letters,
digits and ``_ . - + :`` (``:`` for the ``module:Class`` names labels default to), at most
:data:`MAX_LABEL` characters. A seed is an integer in ``0 .. MAX_SEED``, which NumPy,
torch and OMPL all take as it is.
"""

from __future__ import annotations

import re

#: The characters of a label (module doc).
LABEL_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+:-]*")
#: Longest label (file names stay well below the file system's limit).
MAX_LABEL = 100
#: Largest seed (OMPL's RNG takes 32 bits).
MAX_SEED = 2**32 - 1


def label_problem(label: object) -> str | None:
    """Why ``label`` is no valid label, or None when it is one."""
    if not isinstance(label, str) or not label:
        return "must be a non-empty text"
    if len(label) > MAX_LABEL:
        return f"longer than {MAX_LABEL} characters"
    if not LABEL_PATTERN.fullmatch(label):
        return (f"{label!r} holds characters a label cannot have: use letters, digits and "
                "_ . - + : (starting with a letter or digit)")
    return None


def seed_problem(seed: object) -> str | None:
    """Why ``seed`` is no valid seed, or None when it is one."""
    if isinstance(seed, bool) or not isinstance(seed, int):
        return f"must be an integer (got {seed!r})"
    if not 0 <= seed <= MAX_SEED:
        return f"must be in 0..{MAX_SEED} (2**32 - 1; got {seed})"
    return None
