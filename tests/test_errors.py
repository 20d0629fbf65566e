"""User errors keep their message and type across processes (pickling)."""

import pickle

from toolkit.errors import CheckpointError, ScenarioError


def test_located_errors_survive_pickling() -> None:
    for cls in (ScenarioError, CheckpointError):
        err = cls("a.yaml", "uavs.starts[0]", "inside obstacle 'b1'")
        again = pickle.loads(pickle.dumps(err))
        assert type(again) is cls
        assert str(again) == "a.yaml: uavs.starts[0]: inside obstacle 'b1'"
        assert (again.file, again.field, again.reason) == (err.file, err.field, err.reason)
