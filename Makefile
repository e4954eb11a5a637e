# Every target creates (or reuses) the project-local virtual environment .venv first.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
ROBOT  ?= planar3
OUT    ?=
SCENARIO ?=
SAMPLES ?=

.PHONY: gen test bench sim campaign sweep noise venv clean

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps -e .
	touch $(STAMP)

gen: $(STAMP)
	$(PY) -m codegen gen $(ROBOT) $(if $(OUT),--out $(OUT))

test: $(STAMP)
	$(PY) -m pytest -q

bench: $(STAMP)
	$(PY) -m benchmarks

sweep: $(STAMP)
	$(PY) -m benchmarks.robustness sweep

noise: $(STAMP)
	$(PY) -m benchmarks.robustness noise

sim: $(STAMP)
	@test -f generated/$(ROBOT)/__init__.py || $(PY) -m codegen gen $(ROBOT)
	$(PY) -m simulate run $(ROBOT) $(if $(SCENARIO),--scenario $(SCENARIO)) $(if $(OUT),--out $(OUT))

campaign: $(STAMP)
	@test -f generated/$(ROBOT)/__init__.py || $(PY) -m codegen gen $(ROBOT)
	$(PY) -m simulate campaign $(ROBOT) --jobs 2 $(if $(SCENARIO),--scenario $(SCENARIO)) \
	    $(if $(SAMPLES),--samples $(SAMPLES)) $(if $(OUT),--out $(OUT))

clean:
	rm -rf generated/*/build .pytest_cache
