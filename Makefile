# The two commands of README.md: `make run` (every study in studies/ → reports) and `make test`.
# Each creates .venv and installs the pinned dependencies (constraints.txt) when they are missing or stale.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CORES ?= 2
# Debian packages: WeasyPrint's libraries and a font for the PDF reports; the tests also open reports in Chromium.
PDF_PACKAGES := libpango-1.0-0 libpangoft2-1.0-0 libharfbuzz-subset0 fonts-dejavu-core
TEST_PACKAGES := $(PDF_PACKAGES) chromium chromium-driver

.PHONY: run test test-quick bench bench-large lint schemas clean system-packages test-system-packages

$(STAMP): pyproject.toml constraints.txt
	@$(MAKE) --no-print-directory system-packages PACKAGES="$(PDF_PACKAGES)"
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[dev]'
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/snakemake --profile profiles/local --cores $(CORES)
	@echo "Reports: $$(ls results/*/report.html results/*/report.pdf | tr '\n' ' ')"
	@echo "Index of the run: $(CURDIR)/results/index.html"

# Tests run in $(CORES) pytest-xdist workers; work stealing keeps both busy to the end (7.8 min against 10.5 serial).
test: $(STAMP)
	$(BIN)/pytest -q -n $(CORES) --dist worksteal

# The edit-test loop: every test not marked slow (pyproject.toml's markers).
test-quick: $(STAMP)
	$(BIN)/pytest -q -n $(CORES) --dist worksteal -m "not slow"

bench: $(STAMP)
	$(BIN)/python bench/run.py --out bench/results.json
	$(BIN)/python bench/study_parallelism.py --out bench/results.json
	$(BIN)/python bench/identification.py --out bench/results.json
	$(BIN)/python bench/integrators.py --out bench/results.json

# Opt-in (about half an hour on 2 cores): the 5,000-case study of issue 14.
bench-large: $(STAMP)
	$(BIN)/python bench/large_study.py --out bench/results.json

lint: $(STAMP)
	$(BIN)/ruff check src tests bench scripts
	$(BIN)/lint-imports
	$(BIN)/ruff format --check src tests bench scripts
	$(BIN)/snakefmt --check Snakefile rules
	$(BIN)/snakemake --lint --cores 1

schemas: $(STAMP)
	$(BIN)/python -m vdstudy.json_schemas schemas

# Install the missing ones of the Debian packages in PACKAGES (as root, with apt-get), else say what is missing.
system-packages:
	@if ! command -v dpkg-query >/dev/null; then \
	  echo "Not a Debian system: make sure these (Debian names) or their equivalents are installed: $(PACKAGES)"; \
	  exit 0; \
	fi; \
	missing=$$(for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -z "$$missing" ]; then exit 0; fi; \
	if command -v apt-get >/dev/null && [ "$$(id -u)" = 0 ]; then \
	  export DEBIAN_FRONTEND=noninteractive; \
	  apt-get install -y --no-install-recommends $$missing || \
	    { apt-get update && apt-get install -y --no-install-recommends $$missing; }; \
	else \
	  echo "Missing system packages: $$missing (pango and a font for the PDF reports, chromium for the tests)." \
	    "Install them: sudo apt-get install --no-install-recommends" $$missing; \
	fi

test-system-packages:
	@$(MAKE) --no-print-directory system-packages PACKAGES="$(TEST_PACKAGES)"

clean:
	rm -rf results logs benchmarks .snakemake
