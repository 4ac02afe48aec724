# Everything runs inside .venv; `make venv` creates it from this machine's Python.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: venv test test-slow demo clean

$(BIN)/activate: pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --upgrade pip >/dev/null
	$(BIN)/pip install -e '.[dev]'
	touch $(BIN)/activate

venv: $(BIN)/activate

## the default (fast) test run: unit + simulator tests, no slow ones
test: venv
	$(BIN)/python -m pytest -q

## the slow tests (longer simulations, training runs)
test-slow: venv
	$(BIN)/python -m pytest -q -m slow

## the main job: collect a small dataset and render a scene
demo: venv
	$(BIN)/python -m perception.collect --objects 2 3 4 --samples 300 --workers 2 --seed 0 --out data/demo --force
	$(BIN)/python -m perception.render --objects 4 --seed 0 --out data/demo/scene.png

clean:
	rm -rf $(VENV) data runs domains plans
