# Front door.  Every target bootstraps its own virtual environment (.venv) and
# installs the project into it on first use, so a fresh clone needs only `make`.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
LATEX_BUILD := build/latex
DOCS_BUILD  := build/docs
DOCS_STAMP  := $(VENV)/.installed-docs

.PHONY: help derive test check test_update latex bench figures reproduce docs clean

help:
	@echo "make derive       regenerate generated/ from derive/ and templates/ (verified first)"
	@echo "make test         run the test suite (about 8.5 minutes on 2 cores)"
	@echo "make check        the fast subset for an edit-test loop (about 22 s on 2 cores)"
	@echo "make test_update  make derive, then make test"
	@echo "make docs         the documentation site (Sphinx) into $(DOCS_BUILD)/index.html"
	@echo "make latex        build generated/latex/document.tex to $(LATEX_BUILD)/document.pdf"
	@echo "make bench        throughput and accuracy against the alternatives"
	@echo "make figures      regenerate the thesis figures into results/figures/"
	@echo "make reproduce    the real-damper maps (results/switching_maps.json), the policy table"
	@echo "                  (results/policies.json), the seat model's real dampers"
	@echo "                  (results/seat_real_damper.json), the full car's four real dampers"
	@echo "                  (results/full_car_real_dampers.json), figures,"
	@echo "                  results/reproduction.{json,md}, results/report.pdf (needs pdflatex)"

$(STAMP): pyproject.toml
	@echo "make: creating $(VENV) and installing the project (first run only)"
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	@# The dependencies of every extra come from the wheel's metadata; the package
	@# itself is then taken out again and the checkout put on the path instead, so
	@# that the venv always runs the code in this folder (what an editable install
	@# does, without setuptools's banner for the templates/ and models/ mapping).
	$(PY) -m pip install --quiet '.[dev]'
	$(PY) -m pip uninstall --quiet --yes semiactive-h2
	$(PY) -c "import sysconfig, pathlib; pathlib.Path(sysconfig.get_paths()['purelib'], 'semiactive_h2_checkout.pth').write_text('$(CURDIR)\\n')"
	@touch $(STAMP)

# the docs extra on top of the dev one, the package again taken out (see above)
$(DOCS_STAMP): $(STAMP)
	$(PY) -m pip install --quiet '.[docs]'
	$(PY) -m pip uninstall --quiet --yes semiactive-h2
	@touch $(DOCS_STAMP)

# HTML with warnings as errors; no network (MathJax from a package); the gallery runs
docs: $(DOCS_STAMP)
	$(PY) -m sphinx -b html -W --keep-going -q docs $(DOCS_BUILD)
	@echo "make docs: $(DOCS_BUILD)/index.html"

derive: $(STAMP)
	$(PY) -m derive

# one worker per core, each test file whole on one worker (its module fixtures once)
test: $(STAMP)
	$(PY) -m pytest -n auto --dist loadfile

# The thesis car's derivation, every model against its independent references, a
# model of one's own end to end, the generated modules' doctests and the README tour;
# no full derive, no LaTeX build, no studies.
CHECK := tests/test_bad_input.py tests/test_quarter_car_derivation.py tests/test_models_against_references.py \
         tests/test_generated_fresh.py tests/test_model_of_ones_own.py generated README.md

check: $(STAMP)
	$(PY) -m pytest -q -n 2 --dist loadfile -m "not slow" $(CHECK)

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
	$(PY) -m benchmarks.full_car
	$(PY) -m benchmarks.half_car
	$(PY) -m benchmarks.chain
	$(PY) -m benchmarks.switching
	$(PY) -m benchmarks.policy_tuning
	$(PY) -m benchmarks.joint_optima

figures: $(STAMP)
	$(PY) -m studies.figures

reproduce: $(STAMP)
	$(PY) -m studies.switching_maps
	$(PY) -m studies.policy_comparison
	$(PY) -m studies.semiactive_bound
	$(PY) -m studies.inerter_layouts
	$(PY) -m studies.model_dampers
	$(PY) -m studies.several_dampers
	$(PY) -m studies.full_car_random_road
	$(PY) -m studies.figures
	$(PY) -m studies.reproduction
	$(PY) -m studies.report

clean:
	rm -rf build .pytest_cache docs/_auto
