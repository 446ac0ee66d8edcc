# The build's Python: a venv at $(PYENV) with the PyPI packages of
# python/requirements.txt (never the system Python's site-packages), and
# the skog package installed into it against this build's libskog.
# `make pyenv` makes it; the hosts' builds (plugins/fmu, plugins/mujoco)
# take headers and libraries from it. Once made it is reused offline;
# make deps remakes it when requirements.txt changes (python/pyenv.sh).
# Included by the top-level Makefile before the plug-ins; paths are from the top.
#
# Other parts may use: PYENV, PYENV_STAMP (an order-only prerequisite: "the
# venv is there"), PYENV_PY (its python), PYENV_SITE (its site-packages),
# SKOG_PY_STAMP (the skog package is installed), PYTHON_TESTS (pytest
# files or folders; parts add theirs).

# One venv for the normal and the sanitizer build ($(BUILD)/san), so that
# make test installs it once.
PYENV       ?= $(patsubst %/san,%,$(BUILD))/pyenv
PYENV_STAMP := $(PYENV)/.skog-requirements
PYENV_PY    := $(PYENV)/bin/python
PYENV_SITE   = $(shell $(PYENV_PY) -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])' 2>/dev/null)
SKOG_PY_STAMP := $(PYENV)/.skog-package
SKOG_PY_SRC := python/pyproject.toml python/setup.py $(wildcard python/skog/*.py)
PYTHON_TESTS += python/tests

.PHONY: pyenv python-tests
pyenv: $(PYENV_STAMP) $(SKOG_PY_STAMP)

$(PYENV_STAMP):
	@sh python/pyenv.sh $(PYENV) python/requirements.txt

# pip builds in python/build (ignored by git); no build isolation, so that a
# reinstall needs no network.
$(SKOG_PY_STAMP): $(SKOG_PY_SRC) $(BUILD)/lib/libskog.so | $(PYENV_STAMP)
	SKOG_LIBRARY=$(abspath $(BUILD)/lib/libskog.so.0) $(PYENV)/bin/pip install --quiet \
	  --disable-pip-version-check --no-build-isolation --no-deps --force-reinstall ./python
	touch $@

# pytest over PYTHON_TESTS, counted into $(RESULTS) like the other stages.
python-tests: $(SKOG_PY_STAMP) bins
	@echo "== Python tests (pytest)"
	@SKOG_TOP=$(abspath .) SKOG_BUILD=$(abspath $(BUILD)) \
	  sh python/run-pytest.sh $(PYENV_PY) $(RESULTS) $(PYTHON_TESTS) || true

# The shell tests run the docs' Python examples (test_docs_hosts.sh), which
# import the package: install it first.
sh-tests: $(SKOG_PY_STAMP)
