"""The method registry: every entry imports and is a Controller; bad specs are user errors."""

from __future__ import annotations

import pytest

from toolkit.controller import Controller
from toolkit.errors import ConfigError
from toolkit.methods import builtin, builtin_names, make_method, method_class, parse_spec


@pytest.mark.parametrize("name", builtin_names())
def test_every_entry_imports_a_controller_class(name):
    cls = method_class(name)
    for attr in ("reset", "act"):
        assert callable(getattr(cls, attr))
    if not builtin(name).needs_arg:
        method = make_method(name)
        assert isinstance(method, Controller)
        assert method.name == name


def test_specs_parse_and_bad_ones_name_the_problem():
    assert parse_spec("vdn=runs/a/policy.pt") == ("vdn", "runs/a/policy.pt")
    assert parse_spec(" sweep ") == ("sweep", None)
    known = "known: assign-idqn, .*classical, idqn"
    with pytest.raises(ConfigError, match=f"unknown method 'vdm'.*{known}"):
        make_method("vdm=x.pt", "--methods")
    with pytest.raises(ConfigError, match="qmix needs a checkpoint"):
        make_method("qmix")


def test_a_missing_checkpoint_is_a_user_error(tmp_path):
    from toolkit.errors import ReconError

    with pytest.raises(ReconError, match="policy.pt"):
        make_method(f"vdn={tmp_path / 'policy.pt'}")
