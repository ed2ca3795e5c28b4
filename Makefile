# tamkit — everyday commands. `make demo` and `make test` work on a fresh machine.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: demo test lint bench figures clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	touch $(STAMP)

## demo: set up, generate the default TAM (6 tones x 512 px, every level) and its report into demo/
demo: $(STAMP)
	$(BIN)/tamkit generate --out demo/tam
	@echo "open demo/tam/report.html"

## test: set up and run the test suite
test: $(STAMP)
	$(BIN)/python -m pytest

## lint: ruff, as CI runs it
lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

## bench: generator speed, memory and accuracy at 256, 512, 1024 (results go in docs/benchmarks.md)
bench: $(STAMP)
	$(BIN)/python benchmarks/bench_generate.py

## figures: regenerate the pictures in docs/ and README.md
figures: $(STAMP)
	$(BIN)/python docs/make_figures.py

clean:
	rm -rf demo .pytest_cache .ruff_cache
