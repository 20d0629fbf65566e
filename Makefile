# Two entry points, each creating or reusing the virtual environment in .venv:
#   make quick   the main job: validate the scenarios and run the quick benchmark suite
#   make test    install what the tests need (the test and interop extras), lint, and run
#                the test suite
VENV ?= .venv
# A second venv with the base install alone (no test extras): the README's commands are run
# in it by tests/test_readme_commands.py, so a dependency missing from pyproject.toml fails.
BASE_VENV ?= .venv-base
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
OUT ?= runs/quick

.PHONY: quick test lint perf clean

$(VENV)/bin/python:
	python3 -m venv $(VENV)
	$(PIP) install -q --upgrade pip

$(VENV)/.base: $(VENV)/bin/python pyproject.toml constraints.txt
	$(PIP) install -q -c constraints.txt -e .
	touch $@

$(VENV)/.test: $(VENV)/.base
	$(PIP) install -q -c constraints.txt -e ".[test,interop]"
	touch $@

$(BASE_VENV)/.base: pyproject.toml constraints.txt
	python3 -m venv $(BASE_VENV)
	$(BASE_VENV)/bin/python -m pip install -q --upgrade pip
	$(BASE_VENV)/bin/python -m pip install -q -c constraints.txt -e .
	touch $@

quick: $(VENV)/.base
	$(VENV)/bin/recon validate scenarios/*.yaml
	$(VENV)/bin/recon bench --suite scenarios/suites/quick.yaml --out $(OUT) --workers 2 --resume

lint: $(VENV)/.test
	$(VENV)/bin/ruff check .

test: lint $(BASE_VENV)/.base
	RECON_BASE_VENV=$(BASE_VENV) $(VENV)/bin/python -m pytest -q

perf: $(VENV)/.base
	$(VENV)/bin/recon perf

clean:
	rm -rf $(VENV) $(BASE_VENV) .pytest_cache .ruff_cache
