# modalmotion developer commands. Every target bootstraps .venv on a fresh machine.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: help demo test test-fast lint bench clean

help:        ## list targets
	@grep -E '^[a-z-]+:.*##' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "%-12s %s\n",$$1,$$2}'

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -e '.[dev,peers]' || $(BIN)/python -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

demo: $(STAMP)   ## the main job on bundled defaults: writes demo-out/
	$(BIN)/modalmotion demo --out demo-out

test: $(STAMP)   ## the whole suite: unit, property, doctests, CLI, slow tests
	$(BIN)/python -m pytest

test-fast: $(STAMP)  ## the suite without tests marked slow
	$(BIN)/python -m pytest -m "not slow"

lint: $(STAMP)   ## style, format, types, architecture (import layers)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy
	$(BIN)/lint-imports

bench: $(STAMP)  ## tables: median times, ratio to baselines, peak memory
	$(BIN)/python benchmarks/run.py

clean:       ## remove the virtual environment and outputs
	rm -rf $(VENV) demo-out .pytest_cache .mypy_cache .ruff_cache
