# Everything runs inside .venv; `make venv` creates it from this machine's Python.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin

.PHONY: venv lint test test-slow test-ray demo reproduce reproduce-quick clean

$(BIN)/activate: pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --upgrade pip >/dev/null
	$(BIN)/pip install -e '.[dev]'
	touch $(BIN)/activate

venv: $(BIN)/activate

## ruff (pyproject.toml [tool.ruff]: syntax errors, undefined / unused names); part of `make test`
lint: venv
	$(BIN)/python -m ruff check .

## the default (fast) test run: lint, then unit + simulator tests, no slow ones
test: venv lint
	$(BIN)/python -m pytest -q

## the slow tests (longer simulations, training runs)
test-slow: venv
	$(BIN)/python -m pytest -q -m slow

## the Ray backend's tests, slow ones included (installs ray, the `ray` extra, if it is missing)
test-ray: venv
	$(BIN)/python -c "import ray" 2>/dev/null || $(BIN)/pip install 'ray>=2.9'
	$(BIN)/python -m pytest -q -m '' tests/test_collect_ray.py tests/test_parallel.py

## the main job: plan and execute a 4-block tower with the embedded default model and domain
demo: venv
	$(BIN)/python -m planning.solve --objects 4 --seed 3 --goal "o0 o1 o2 o3" --execute --render --out plans/demo

## the whole pipeline from scratch into runs/reproduce (30-60 minutes here; resumes when rerun);
## summary also in benchmarks/results/reproduce.{json,md}
reproduce: venv
	$(BIN)/python -m benchmarks.reproduce

## the same, small: runs/reproduce_quick in 2-3 minutes (summary there only)
reproduce-quick: venv
	$(BIN)/python -m benchmarks.reproduce --quick

clean:
	rm -rf $(VENV) data runs domains plans
