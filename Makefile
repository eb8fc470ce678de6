# motiongen: every target is self-sufficient on a fresh machine (creates .venv if missing).
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
NODE_VALIDATOR := node_modules/gltf-validator/package.json
# The gallery test drives Debian's chromium headless (playwright-core, no browser download).
CHROMIUM := /usr/bin/chromium
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# FBX is read and written by Blender's bpy (Python 3.11, numpy < 2), in a venv of its own next to .venv
# (`motiongen setup fbx`, about 30 s and 1 GB); the tests find it through MOTIONGEN_BPY_PYTHON. The FBX
# tests' independent reader is Assimp's command line (Debian's assimp-utils).
BPY_VENV := .venv-bpy
BPY_STAMP := $(BPY_VENV)/.installed
ASSIMP := /usr/bin/assimp
FBX_ENV := MOTIONGEN_BPY_PYTHON=$(abspath $(BPY_VENV))/bin/python

.PHONY: demo test test-fbx test-slow bench install clean fbx

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	# torch pinned: the CPU build on disk; an unpinned torch would pull a multi-GB CUDA build.
	$(PY) -m pip install -q torch==2.13.0
	$(PY) -m pip install -q -e '.[dev]'
	touch $(STAMP)

$(NODE_VALIDATOR): package.json
	npm install --no-audit --no-fund --silent
	touch $(NODE_VALIDATOR)

$(CHROMIUM):
	$(SUDO) apt-get update -qq
	DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq chromium

$(ASSIMP):
	$(SUDO) apt-get update -qq
	DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq assimp-utils

$(BPY_STAMP): $(STAMP)
	$(VENV)/bin/motiongen setup fbx --venv $(BPY_VENV)
	touch $(BPY_STAMP)

fbx: $(BPY_STAMP) $(ASSIMP)

install: $(STAMP)

demo: $(STAMP) $(NODE_VALIDATOR)
	$(VENV)/bin/motiongen demo --out demo-out

test: $(STAMP) $(NODE_VALIDATOR) $(CHROMIUM) $(BPY_STAMP) $(ASSIMP)
	$(FBX_ENV) $(PY) -m pytest

test-fbx: $(STAMP) $(BPY_STAMP) $(ASSIMP)
	$(FBX_ENV) $(PY) -m pytest -m fbx

test-slow: $(STAMP) $(NODE_VALIDATOR) $(CHROMIUM) $(BPY_STAMP) $(ASSIMP)
	$(FBX_ENV) $(PY) -m pytest -m slow

bench: $(STAMP) $(NODE_VALIDATOR) $(CHROMIUM)
	@if [ ! -f data/cmu30.npz ] && [ -f ../shared/data/cmu/cmu-mocap.zip ]; then \
		$(VENV)/bin/motiongen data prepare --source ../shared/data/cmu/cmu-mocap.zip --out data/cmu30.npz; fi
	for b in benchmarks/[a-z]*.py; do echo "== $$b"; $(PY) $$b || exit 1; done

clean:
	rm -rf $(VENV) $(BPY_VENV) node_modules demo-out .pytest_cache
