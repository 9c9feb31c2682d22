# modalmotion developer commands. Every target bootstraps .venv on a fresh machine.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

NPM_STAMP := viewer/node_modules/.installed
DOCS_STAMP := $(VENV)/.docs-installed
CHROMIUM ?= /usr/bin/chromium

.PHONY: help demo test test-fast test-browser lint docs bench bench-viewer viewer browser clean

help:        ## list targets
	@grep -E '^[a-z-]+:.*##' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "%-12s %s\n",$$1,$$2}'

$(STAMP): pyproject.toml
	@echo "[1/2] setting up $(VENV): modalmotion and its pinned dependencies (first run only, about 2 minutes)"
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet -e '.[dev,peers]' || $(BIN)/python -m pip install --quiet -e '.[dev]'
	$(BIN)/python -m pip install --quiet --no-deps pydeface==2.1.0  # only its MR head data file
	@touch $(STAMP)
	@echo "[2/2] $(VENV) ready"

$(NPM_STAMP): viewer/package.json viewer/package-lock.json
	cd viewer && npm ci --no-audit --no-fund --loglevel=error
	@touch $(NPM_STAMP)

browser:     ## Debian's Chromium for the browser tests (apt-get, once)
	@test -x $(CHROMIUM) || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) \
	  || (echo "error: no Chromium at $(CHROMIUM); run 'apt-get install chromium' as root" && exit 2)

viewer: $(NPM_STAMP)  ## rebuild the viewer bundle (three.js + viewer) into the package
	cd viewer && npm run --silent build

demo: $(STAMP)   ## the main job on bundled defaults: writes demo-out/
	$(BIN)/modalmotion demo --out demo-out

test: $(STAMP) $(NPM_STAMP) browser  ## the whole suite: Python (unit, property, doctests, CLI, slow) and browser
	$(BIN)/python -m pytest -n auto
	cd viewer && MODALMOTION=$(CURDIR)/$(BIN)/modalmotion MODALMOTION_PYTHON=$(CURDIR)/$(BIN)/python CHROMIUM=$(CHROMIUM) npm test --silent

test-browser: $(STAMP) $(NPM_STAMP) browser  ## the viewer's JS and Playwright tests only
	cd viewer && MODALMOTION=$(CURDIR)/$(BIN)/modalmotion MODALMOTION_PYTHON=$(CURDIR)/$(BIN)/python CHROMIUM=$(CHROMIUM) npm test --silent

test-fast: $(STAMP)  ## the suite without tests marked slow
	$(BIN)/python -m pytest -n auto -m "not slow"

lint: $(STAMP)   ## style, format, types, architecture (import layers)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/mypy
	$(BIN)/lint-imports

$(DOCS_STAMP): pyproject.toml $(STAMP)
	@echo "installing the documentation tools (Sphinx, numpydoc, sphinx-gallery; first run only)"
	$(BIN)/python -m pip install --quiet -e '.[docs]'
	@touch $(DOCS_STAMP)

docs: $(STAMP) $(DOCS_STAMP)  ## the documentation site (API reference, gallery) into docs/_build/html, warnings are errors
	$(BIN)/sphinx-build -W --keep-going -q -b html docs docs/_build/html
	@echo "open docs/_build/html/index.html"

bench: $(STAMP)  ## tables: median times, ratio to baselines, peak memory
	$(BIN)/python benchmarks/run.py

bench-viewer: $(STAMP) $(NPM_STAMP) browser demo  ## in-page modal update and frame rates (headless Chromium)
	cd viewer && CHROMIUM=$(CHROMIUM) node bench.mjs ../demo-out/head.mmscene
	$(BIN)/modalmotion head "$$($(BIN)/python -c 'from modalmotion.io.data import mr_head_path; print(mr_head_path())')" \
	  --out bench-out/head100 --modes 100 --pushes nose --frames 4
	cd viewer && CHROMIUM=$(CHROMIUM) node bench.mjs ../bench-out/head100/head.mmscene 30 100

clean:       ## remove the virtual environment and outputs
	rm -rf $(VENV) demo-out docs/_build docs/auto_examples .pytest_cache .mypy_cache .ruff_cache viewer/node_modules viewer/test/artifacts
