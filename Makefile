# The verbs people type. Everything installs into .venv from PyPI (and npm for the
# MCAP TypeScript reader used by the tests).
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(VENV)/bin/pip
DATA_DIR ?= data
HOST ?= 127.0.0.1
PORT ?= 8000

.PHONY: run test lint bench install install-test clean

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -q --upgrade pip
	$(PIP) install -q -e .
	touch $@

$(VENV)/.installed-test: $(VENV)/.installed pyproject.toml
	$(PIP) install -q -e '.[test,lint]'
	touch $@

install: $(VENV)/.installed

install-test: $(VENV)/.installed-test
	@if [ -f tests/js/package.json ]; then cd tests/js && npm install --no-audit --no-fund --silent; fi

run: install
	$(VENV)/bin/stickslip migrate --data-dir $(DATA_DIR)
	$(VENV)/bin/stickslip serve --host $(HOST) --port $(PORT) --data-dir $(DATA_DIR)

test: install-test
	$(PY) -m pytest -q

lint: install-test
	$(VENV)/bin/ruff check simcore service tests bench
	$(VENV)/bin/ruff format --check simcore service tests bench
	$(VENV)/bin/mypy simcore

bench: install-test
	$(PY) -m bench

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
