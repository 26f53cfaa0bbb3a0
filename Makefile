# softgl: two commands do all the set-up on a fresh machine.
#   make demo   creates .venv, installs softgl, renders the built-in scene to demo.png
#   make test   installs the test dependencies (Mesa's OSMesa included) and runs the whole suite
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin

.PHONY: demo test install install-test mesa bench fuzz clean-cache

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip

$(VENV)/.installed: pyproject.toml | $(BIN)/python
	$(BIN)/python -m pip install --quiet -e .
	touch $@

$(VENV)/.installed-test: pyproject.toml $(VENV)/.installed
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $@

install: $(VENV)/.installed

install-test: $(VENV)/.installed-test mesa

# Mesa (llvmpipe through OSMesa) is the reference of the differential tests: Debian's libosmesa6.
mesa:
	@if ldconfig -p | grep -q 'libOSMesa\.so'; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
		echo "installing Debian's libosmesa6 (Mesa's OSMesa) for the differential tests"; \
		apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libosmesa6 >/dev/null; \
	else \
		echo "warning: libOSMesa is missing and cannot be installed here (needs root and apt-get);"; \
		echo "         the differential tests will be skipped (they fail instead when CI=true)"; \
	fi

demo: install
	$(BIN)/softgl demo --output demo.png

# The fuzz suite runs a subset here (about 16,000 random call sequences); make fuzz runs 100,000.
test: install-test
	SOFTGL_FUZZ_CASES=16000 $(BIN)/python -m pytest -q

fuzz: install-test
	$(BIN)/python -m tests.fuzz --cases 100000

bench: install-test
	$(BIN)/python -m benchmarks

clean-cache:
	rm -rf $${XDG_CACHE_HOME:-$$HOME/.cache}/softgl
