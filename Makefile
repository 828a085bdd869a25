# The verbs people type. Everything installs into .venv from PyPI, the MCAP TypeScript
# reader and playwright the archive tests use into tests/js/node_modules from npm, and
# the Chromium that the viewer test drives from Debian's packages (apt-get, as root).
PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(VENV)/bin/pip
DATA_DIR ?= data
HOST ?= 127.0.0.1
PORT ?= 8000

.PHONY: run test lint bench install install-test chromium clean

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	$(PIP) install -q -e '.[dask]'
	touch $@

$(VENV)/.installed-test: $(VENV)/.installed pyproject.toml
	$(PIP) install -q -e '.[test,lint]'
	touch $@

tests/js/node_modules/.installed: tests/js/package.json tests/js/package-lock.json
	cd tests/js && npm ci --no-audit --no-fund --silent
	touch $@

install: $(VENV)/.installed

# Debian's chromium (playwright's own browser download is not used): only when missing.
chromium:
	@if [ -x /usr/lib/chromium/chromium ] || command -v chromium >/dev/null 2>&1; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
		apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; \
	else echo "chromium is missing: install Debian's chromium package (apt-get install chromium)" >&2; exit 1; fi

install-test: $(VENV)/.installed-test tests/js/node_modules/.installed chromium

run: install
	$(VENV)/bin/stickslip migrate --data-dir $(DATA_DIR)
	$(VENV)/bin/stickslip serve --host $(HOST) --port $(PORT) --data-dir $(DATA_DIR)

# Two worker processes (pytest-xdist), one a core on the 2-core CI machine: much of the suite
# waits on servers, browsers and pool processes it started, so one process left a core idle.
# A test file stays on one worker (--dist loadfile): its module's server or browser starts once.
test: install-test
	$(PY) -m pytest -q -n 2 --dist loadfile --durations=25

lint: install-test
	$(VENV)/bin/ruff check simcore service tests bench
	$(VENV)/bin/ruff format --check simcore service tests bench
	$(VENV)/bin/mypy simcore service

bench: install-test
	$(PY) -m bench

clean:
	rm -rf $(VENV) tests/js/node_modules tests/artifacts .pytest_cache .mypy_cache .ruff_cache
