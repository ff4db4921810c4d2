# Front door.  Every target bootstraps its own virtual environment (.venv) and
# installs the project into it on first use, so a fresh clone needs only `make`.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
LATEX_BUILD := build/latex

.PHONY: help derive test test_update latex bench figures reproduce clean

help:
	@echo "make derive       regenerate generated/ from derive/ and templates/ (verified first)"
	@echo "make test         run the test suite"
	@echo "make test_update  make derive, then make test"
	@echo "make latex        build generated/latex/document.tex to $(LATEX_BUILD)/document.pdf"
	@echo "make bench        throughput and accuracy against the alternatives"
	@echo "make figures      regenerate the thesis figures into results/figures/"
	@echo "make reproduce    the real-damper maps (results/switching_maps.json), figures,"
	@echo "                  results/reproduction.{json,md}, results/report.pdf (needs pdflatex)"

$(STAMP): pyproject.toml
	@echo "make: creating $(VENV) and installing the project (first run only)"
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

derive: $(STAMP)
	$(PY) -m derive

test: $(STAMP)
	$(PY) -m pytest

test_update: derive test

latex: $(STAMP)
	@command -v pdflatex >/dev/null || { echo "make latex: pdflatex not found (Debian: texlive-latex-base texlive-latex-recommended)"; exit 1; }
	@mkdir -p $(LATEX_BUILD)
	cd generated/latex && for pass in 1 2; do \
	  pdflatex -interaction=nonstopmode -halt-on-error -output-directory=../../$(LATEX_BUILD) document.tex >/dev/null || \
	  { tail -n 30 ../../$(LATEX_BUILD)/document.log; exit 1; }; done
	@echo "make latex: $(LATEX_BUILD)/document.pdf"

bench: $(STAMP)
	$(PY) -m benchmarks.quarter_car
	$(PY) -m benchmarks.peaks
	$(PY) -m benchmarks.models
	$(PY) -m benchmarks.switching

figures: $(STAMP)
	$(PY) -m studies.figures

reproduce: $(STAMP)
	$(PY) -m studies.switching_maps
	$(PY) -m studies.figures
	$(PY) -m studies.reproduction
	$(PY) -m studies.report

clean:
	rm -rf build .pytest_cache
