# Two entry points, each creating or reusing the virtual environment in .venv:
#   make quick   the main job: validate the scenarios and run the quick benchmark suite
#   make test    install what the tests need (the test and interop extras), lint, and run
#                the test suite
VENV ?= .venv
# A venv outside the checkout with the built wheel alone, installed non-editable (no test
# extras): tests/test_readme_commands.py runs the README's commands in it from another
# folder, so a dependency missing from pyproject.toml or a file the wheel lacks fails there.
BASE_VENV ?= $(or $(TMPDIR),/tmp)/recon-base-$(shell printf '%s' '$(CURDIR)' | cksum | cut -d' ' -f1)
DIST ?= $(BASE_VENV)/dist
PY := $(VENV)/bin/python
PIP := $(PY) -m pip
OUT ?= runs/quick
# PyTorch's CPU build (no GPU needed): constraints-cpu.txt pins torch==<version>+cpu, found on
# PyTorch's CPU wheel index, so no resolver can swap in the CUDA build. A machine that cannot
# reach that index (one with a local wheel folder in its pip configuration) fails over to its
# other sources at once: --retries 0.
TORCH_INDEX ?= https://download.pytorch.org/whl/cpu
PIP_PINNED := install -q --retries 0 --extra-index-url $(TORCH_INDEX) -c constraints-cpu.txt
# Tests whose recordings must hold on any CPU, rerun with PyTorch's plain kernels and numba
# compiled for a generic x86-64/ARM target (in their own kernel cache).
GENERIC_TESTS := tests/learn/test_no_allocator_golden.py tests/sim/test_control_golden.py \
                 tests/sim/test_disturbed_golden.py
GENERIC_CACHE ?= $(BASE_VENV)/numba-generic

.PHONY: quick test lint perf wheel test-wheel test-generic warmup clean

$(VENV)/bin/python:
	python3 -m venv $(VENV)
	$(PIP) install -q --upgrade pip

$(VENV)/.base: $(VENV)/bin/python pyproject.toml setup.py constraints.txt constraints-cpu.txt
	$(PIP) $(PIP_PINNED) -e .
	touch $@

$(VENV)/.test: $(VENV)/.base
	$(PIP) $(PIP_PINNED) -e ".[test,interop]"
	touch $@

$(BASE_VENV)/.deps: pyproject.toml constraints.txt constraints-cpu.txt
	python3 -m venv $(BASE_VENV)
	$(BASE_VENV)/bin/python -m pip install -q --upgrade pip
	$(BASE_VENV)/bin/python -m pip $(PIP_PINNED) $(DIST)/*.whl
	touch $@

# The wheel, rebuilt on every run (a few seconds) and installed over the last one, no deps.
wheel: $(VENV)/.base
	rm -rf $(DIST) build
	$(PIP) wheel -q --no-deps -w $(DIST) .
	rm -rf build
	@ls -l $(DIST)/*.whl

test-wheel: wheel $(BASE_VENV)/.deps
	$(BASE_VENV)/bin/python -m pip install -q --no-deps --force-reinstall $(DIST)/*.whl
	cd $(BASE_VENV) && bin/recon scenarios >/dev/null && bin/recon validate paper tiny \
	  && bin/python -c "from toolkit.envs import recon_v0; recon_v0.parallel_env().reset(seed=0)"

test-generic: $(VENV)/.test
	ATEN_CPU_CAPABILITY=default NUMBA_CPU_NAME=generic NUMBA_CACHE_DIR=$(GENERIC_CACHE) \
	  $(PY) -m pytest -q -p no:cacheprovider $(GENERIC_TESTS)

warmup: $(VENV)/.base
	$(VENV)/bin/recon warmup

quick: warmup
	$(VENV)/bin/recon validate scenarios/*.yaml
	$(VENV)/bin/recon bench --suite scenarios/suites/quick.yaml --out $(OUT) --workers 2 --resume

lint: $(VENV)/.test
	$(VENV)/bin/ruff check .

test: lint test-wheel test-generic
	RECON_BASE_VENV=$(BASE_VENV) $(VENV)/bin/python -m pytest -q

perf: $(VENV)/.base
	$(VENV)/bin/recon perf

clean:
	rm -rf $(VENV) $(BASE_VENV) build .pytest_cache .ruff_cache
