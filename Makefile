# tribosph — top-level entry points. `make run` and `make test` are the quick start.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
PYTHON ?= /usr/bin/python3
REFERENCE ?= configs/paper/reference-16k.toml
REFERENCE_OUT ?= results/reference-16k

.PHONY: all deps configure build test run reproduce clean format

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake --preset release >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

run: build
	$(BUILD_DIR)/tribosph run $(REFERENCE) --out $(REFERENCE_OUT) --force
	$(PYTHON) scripts/plot_friction.py $(REFERENCE_OUT)
	@echo "results in $(REFERENCE_OUT)/ (summary.json, timeseries.csv, friction.png)"

reproduce: build
	scripts/reproduce.sh

format:
	@find src tests bench -name '*.hpp' -o -name '*.cpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD_DIR)
