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

# The references of the differential tests, all from Debian: Mesa's OSMesa (libosmesa6) for the
# scenes; freeglut (libglut3.12) with Mesa's GLX (libgl1-mesa-dri, libglx-mesa0) on an Xvfb
# display for the GLUT programs; xdotool to drive softgl run --window.
DEBIAN_TEST_PACKAGES := libosmesa6 libglut3.12 libgl1-mesa-dri libglx-mesa0 xvfb xdotool

mesa:
	@if ldconfig -p | grep -q 'libOSMesa\.so' && ldconfig -p | grep -q 'libglut\.so\.3' && \
		command -v Xvfb >/dev/null && command -v xdotool >/dev/null; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
		echo "installing Debian's $(DEBIAN_TEST_PACKAGES) for the differential tests"; \
		apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
			$(DEBIAN_TEST_PACKAGES) >/dev/null; \
	else \
		echo "warning: some of $(DEBIAN_TEST_PACKAGES) are missing and cannot be installed here"; \
		echo "         (needs root and apt-get); the differential tests that need them will be"; \
		echo "         skipped (they fail instead when CI=true)"; \
	fi

demo: install
	$(BIN)/softgl demo --output demo.png

# The fuzz suite runs a subset here (about 16,000 random call sequences); make fuzz runs 100,000.
test: install-test
	SOFTGL_FUZZ_CASES=16000 $(BIN)/python -m pytest -q

fuzz: install-test
	$(BIN)/python -m tests.fuzz --cases 100000
	$(BIN)/python -m tests.fuzz --cases 20000 --textured

bench: install-test
	$(BIN)/python -m benchmarks

clean-cache:
	rm -rf $${XDG_CACHE_HOME:-$$HOME/.cache}/softgl
