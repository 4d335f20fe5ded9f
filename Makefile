# Two commands do all the set-up on a fresh machine: `make run` and `make test`.
VENV    ?= .venv
PY      := $(VENV)/bin/python
PIP     := $(VENV)/bin/pip
STAMP   := $(VENV)/.installed
TORCH   ?= torch==2.13.0
export HF_HUB_OFFLINE := 1
export TRANSFORMERS_OFFLINE := 1
export TOKENIZERS_PARALLELISM := false

.PHONY: run test check lint setup clean

$(PY):
	python3 -m venv $(VENV)

# Reinstalls only when pyproject.toml changes. torch first: the CPU wheel (a bare
# torch requirement would pull a multi-GB CUDA build).
$(STAMP): pyproject.toml | $(PY)
	$(PIP) install --upgrade pip
	$(PIP) install "$(TORCH)"
	$(PIP) install -e ".[dev]"
	touch $(STAMP)

setup: $(STAMP)

run: $(STAMP)
	$(VENV)/bin/diagbt

test: $(STAMP)
	$(PY) -m pytest -n 2 -q

# The fast loop while working: ruff, mypy and the tests not marked slow (the whole app
# driven through Pilot, property tests, second processes); `make test` runs them all.
check: lint
	$(PY) -m pytest -n 2 -q -m "not slow"

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/mypy diagbt_tui

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
