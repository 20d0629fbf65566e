"""Declared layouts of the flat float64 vectors the numba kernels read, and their cache stamp.

A kernel takes its parameters as one float64 vector (numba compiles faster and calls cheaper
with a few arrays than with many scalars or a record). :class:`Layout` declares such a vector
once, as an ordered tuple of ``(name, size)`` fields; the offsets and the total length are
computed from it at import. Modules copy the offsets into module-level ``int`` constants,
which numba reads as compile-time constants, and pack vectors with :meth:`Layout.pack`, so
the packing code and the kernels cannot disagree on where a value lives.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np


class Layout:
    """An ordered set of named fields, each ``size`` float64 entries long, packed end to end."""

    def __init__(self, fields: tuple[tuple[str, int], ...]) -> None:
        """Declare the fields in order; names must be unique and sizes positive."""
        offsets: dict[str, int] = {}
        sizes: dict[str, int] = {}
        at = 0
        for name, size in fields:
            if name in offsets:
                raise ValueError(f"layout: field {name!r} declared twice")
            if size < 1:
                raise ValueError(f"layout: field {name!r} has size {size}")
            offsets[name] = at
            sizes[name] = int(size)
            at += int(size)
        self.fields = tuple((name, int(size)) for name, size in fields)
        """The declared ``(name, size)`` fields, in order."""
        self.size = at
        """Length of a packed vector."""
        self._offsets = offsets
        self._sizes = sizes

    @classmethod
    def scalars(cls, names: tuple[str, ...] | list[str]) -> Layout:
        """A layout of one entry per name, in the given order."""
        return cls(tuple((name, 1) for name in names))

    def __getitem__(self, name: str) -> int:
        """Offset of field ``name`` (its first entry)."""
        return self._offsets[name]

    def names(self) -> tuple[str, ...]:
        """The field names in order."""
        return tuple(name for name, _ in self.fields)

    def pack(self, values: Mapping[str, object]) -> np.ndarray:
        """A float64 vector (size,) with every field set from ``values`` (flattened row-major).

        ``values`` must hold exactly the declared fields, each with ``size`` numbers.
        """
        missing = [n for n in self._offsets if n not in values]
        extra = [n for n in values if n not in self._offsets]
        if missing or extra:
            raise ValueError(f"layout: missing fields {missing}, unknown fields {extra}")
        out = np.zeros(self.size, dtype=np.float64)
        for name, size in self.fields:
            flat = np.asarray(values[name], dtype=np.float64).ravel()
            if flat.size != size:
                raise ValueError(f"layout: field {name!r} needs {size} values, got {flat.size}")
            at = self._offsets[name]
            out[at : at + size] = flat
        return out

    def unpack(self, vector: np.ndarray) -> dict[str, np.ndarray]:
        """The fields of a packed vector (views), by name."""
        vec = np.asarray(vector)
        if vec.shape != (self.size,):
            raise ValueError(f"layout: vector shape {vec.shape}, expected ({self.size},)")
        return {n: vec[self._offsets[n] : self._offsets[n] + s] for n, s in self.fields}


__all__ = ["Layout"]
