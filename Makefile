# One-command set-up: `make all` runs the pipeline on the built-in corpus,
# `make test` runs the test suite. Both create .venv from requirements.lock first.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
UV_VERSION := 0.13.15
STAMP := $(VENV)/.installed
NODE_STAMP := node_modules/.installed
BROWSER_STAMP := $(VENV)/.browser
ESPEAK_STAMP := $(VENV)/.espeak
CORES ?= all
export NUMBA_CACHE_DIR ?= $(CURDIR)/.numba_cache
# Every rule job is a fresh Python process: without cached bytecode each one recompiles the
# modules it imports (snakemake's own start-up 7.2 s instead of 2.8 s), so our runs write
# bytecode (the first import of a module compiles it once) even where the shell says not to.
unexport PYTHONDONTWRITEBYTECODE

.PHONY: all test venv lock lint dvc-yaml config-docs reference-tables report clean node_modules browser espeak

# The run is recorded in DVC afterwards (outs cached, dvc.lock current), so that `dvc status`
# reports nothing changed and `dvc repro` reruns nothing until code, params or data change.
all: $(STAMP) $(NODE_STAMP) $(ESPEAK_STAMP)
	$(BIN)/snakemake all --cores $(CORES) --workflow-profile profiles/default
	$(BIN)/dvc commit --force --quiet

# Three pytest workers on two cores: the SLURM, DVC-remote and browser tests spend much of their
# time waiting (for the cluster's polling, a server, the browser), and a third worker fills it.
test: $(STAMP) $(NODE_STAMP) $(BROWSER_STAMP) $(ESPEAK_STAMP)
	$(BIN)/python -m pytest -q -n 3 --dist worksteal --durations=8

venv: $(STAMP)

# Re-installs only when the lock or the package metadata change.
$(STAMP): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check uv==$(UV_VERSION)
	$(BIN)/uv pip install --quiet --python $(BIN)/python -r requirements.lock
	$(BIN)/uv pip install --quiet --python $(BIN)/python --no-deps -e .
	touch $@

# jsPsych and its video plugin at the versions pinned in package.json / package-lock.json
# (never committed; the Turing export copies their browser builds into the experiment).
node_modules: $(NODE_STAMP)
$(NODE_STAMP): package.json package-lock.json
	npm ci --no-audit --no-fund --loglevel=error
	touch $@

# The browser test: Debian's chromium (apt, needs root; without it the test is skipped and
# says why) and the Playwright client pinned in requirements-browser.lock.
browser: $(BROWSER_STAMP)
$(BROWSER_STAMP): $(STAMP) requirements-browser.lock
	command -v chromium >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; } || echo "chromium could not be installed: the browser test will be skipped"
	$(BIN)/uv pip install --quiet --python $(BIN)/python -r requirements-browser.lock
	touch $@

# The text front end's voice: Debian's espeak-ng (apt, needs root; without it `speechmorph say`
# says how to install it and its tests are skipped).
espeak: $(ESPEAK_STAMP)
$(ESPEAK_STAMP): $(STAMP)
	command -v espeak-ng >/dev/null || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq espeak-ng >/dev/null; } || echo "espeak-ng could not be installed: speechmorph say needs it"
	command -v espeak-ng >/dev/null && touch $@ || true

# Re-resolve the pinned versions (needs the package registry).
lock: $(STAMP)
	$(BIN)/uv pip compile pyproject.toml -p 3.11 --no-header -o requirements.lock

lint: $(STAMP)
	$(BIN)/snakemake --lint --cores 1
	$(BIN)/snakefmt --check Snakefile workflow

# Regenerate dvc.yaml from the workflow (tests fail while it is stale).
dvc-yaml: $(STAMP)
	$(BIN)/python -m speechmorph.workflow_tools.dvc_yaml --write dvc.yaml

# Regenerate config/README.md from the params schema (tests fail while it is stale).
config-docs: $(STAMP)
	$(BIN)/python -m speechmorph.workflow_tools.config_docs --write config/README.md

# Rewrite the README's and docs' generated tables from docs/reference/*.json.
reference-tables: $(STAMP)
	$(BIN)/python -m speechmorph.report.reference fill

report: $(STAMP)
	$(BIN)/snakemake all --cores 1 --workflow-profile profiles/default --report report.zip

clean:
	rm -rf results .snakemake report.zip
