"""Declared vector layouts: offsets, packing, and the airframe vector they describe."""

from __future__ import annotations

import numpy as np
import pytest

from toolkit.sim import quadrotor
from toolkit.sim.cascade import CTRL_MEM, MEM_LAYOUT
from toolkit.sim.gains import GAIN_LAYOUT, ControllerGains
from toolkit.sim.layout import Layout
from toolkit.sim.quadrotor import AIRFRAMES, N_PARAMS, PARAM_LAYOUT


def test_offsets_run_end_to_end_in_declared_order() -> None:
    lay = Layout((("a", 1), ("b", 3), ("c", 2)))
    assert (lay["a"], lay["b"], lay["c"], lay.size) == (0, 1, 4, 6)
    vec = lay.pack({"a": 7.0, "b": [1.0, 2.0, 3.0], "c": np.array([[4.0, 5.0]])})
    np.testing.assert_array_equal(vec, [7, 1, 2, 3, 4, 5])
    parts = lay.unpack(vec)
    np.testing.assert_array_equal(parts["b"], [1, 2, 3])


@pytest.mark.parametrize(
    "fields, values, match",
    [
        ((("a", 1), ("a", 2)), None, "declared twice"),
        ((("a", 0),), None, "size 0"),
        ((("a", 2),), {"a": [1.0]}, "needs 2 values"),
        ((("a", 1),), {}, "missing fields"),
        ((("a", 1),), {"a": 1.0, "b": 2.0}, "unknown fields"),
    ],
)
def test_bad_layouts_and_packs_are_refused(fields, values, match) -> None:
    with pytest.raises(ValueError, match=match):
        Layout(fields).pack(values)


def test_every_field_of_the_gains_has_its_entry() -> None:
    gains = ControllerGains()
    vec = gains.as_array()
    assert vec.shape == (GAIN_LAYOUT.size,) == (len(ControllerGains.model_fields),)
    for name in ControllerGains.model_fields:
        assert vec[GAIN_LAYOUT[name]] == getattr(gains, name)
    assert MEM_LAYOUT.size == CTRL_MEM == 12


@pytest.mark.parametrize("name", sorted(AIRFRAMES))
def test_airframe_vector_holds_the_airframe(name: str) -> None:
    p = AIRFRAMES[name]()
    vec = p.as_array()
    assert vec.shape == (N_PARAMS,) == (PARAM_LAYOUT.size,)
    parts = PARAM_LAYOUT.unpack(vec)
    # the mixer inverts the allocation: A @ M = I
    mixer = parts["mixer"].reshape(4, 4)
    np.testing.assert_allclose(p.allocation @ mixer, np.eye(4), atol=1e-12)
    np.testing.assert_array_equal(parts["rotor_positions"].reshape(4, 3), p.rotor_positions)
    assert vec[quadrotor.P_HOVER] * 4 * vec[quadrotor.P_MAX_THRUST] == pytest.approx(
        p.mass * p.gravity)
    assert (quadrotor.P_IYY, quadrotor.P_IZZ) == (quadrotor.P_IXX + 1, quadrotor.P_IXX + 2)
