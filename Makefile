# Every target creates (or reuses) the project-local virtual environment .venv first.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
ROBOT  ?= planar3
OUT    ?=
SCENARIO ?=
SAMPLES ?=
# URDF options of `make gen` (docs/urdf.md): chain ends, robot name, ROS package directories
# (space-separated), and further flags such as --keep-angles or --no-urdf-friction.
BASE ?=
TIP ?=
NAME ?=
PACKAGE_PATH ?=
GENFLAGS ?=
WORKERS ?=
SCHEDULER ?=
RESUME ?=

.PHONY: gen test bench sim campaign sweep noise noise-coop venv clean

venv: $(STAMP)

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps -e .
	touch $(STAMP)

gen: $(STAMP)
	$(PY) -m codegen gen $(ROBOT) $(if $(OUT),--out $(OUT)) $(if $(BASE),--base $(BASE)) \
	    $(if $(TIP),--tip $(TIP)) $(if $(NAME),--name $(NAME)) \
	    $(foreach d,$(PACKAGE_PATH),--package-path $(d)) $(GENFLAGS)

test: $(STAMP)
	$(PY) -m pytest -q

bench: $(STAMP)
	$(PY) -m benchmarks

sweep: $(STAMP)
	$(PY) -m benchmarks.robustness sweep

noise: $(STAMP)
	$(PY) -m benchmarks.robustness noise

# The cooperative controller (dual_planar3) under noise, defaults and options off; DURATION in s.
DURATION ?= 600
noise-coop: $(STAMP)
	$(PY) -m benchmarks.coop_noise --duration $(DURATION) --window $$(( $(DURATION) / 6 ))

sim: $(STAMP)
	@test -f generated/$(ROBOT)/__init__.py || $(PY) -m codegen gen $(ROBOT)
	$(PY) -m simulate run $(ROBOT) $(if $(SCENARIO),--scenario $(SCENARIO)) $(if $(OUT),--out $(OUT))

campaign: $(STAMP)
	@test -f generated/$(ROBOT)/__init__.py || $(PY) -m codegen gen $(ROBOT)
	$(PY) -m simulate campaign $(ROBOT) $(if $(SCENARIO),--scenario $(SCENARIO)) \
	    $(if $(SAMPLES),--samples $(SAMPLES)) $(if $(OUT),--out $(OUT)) \
	    $(if $(WORKERS),--workers $(WORKERS)) $(if $(SCHEDULER),--scheduler $(SCHEDULER)) \
	    $(if $(RESUME),--resume)

clean:
	rm -rf generated/*/build .pytest_cache
