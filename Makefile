# geosph: the two commands of the README are `make demo` and `make test`.
# Everything builds into build/ with CMake; scene runs go to out/<scene>/.

BUILD   ?= build
JOBS    ?= 2
CASE    ?= dambreak
OUT     ?= out
BIN      = $(BUILD)
DEBS     = cmake g++ make libeigen3-dev libboost-filesystem-dev libgtest-dev gnuplot-nox libgdal-dev libhypre-dev
export OMP_NUM_THREADS ?= 2
export OMP_WAIT_POLICY ?= PASSIVE

.PHONY: all deps build tools demo test run plots bench bench-scale bench-threads flume-geometry figures validate references clean help

all: build

help:
	@echo "make demo            build, run data/dambreak through the pipeline, write its pictures"
	@echo "make test            build and run the whole test suite"
	@echo "make run CASE=NAME   run data/NAME through discretize, fc, dlsph into out/NAME"
	@echo "make plots CASE=NAME pictures of out/NAME (frames, GIF, curves)"
	@echo "make validate        run the validation cases: errors, a verdict per bound, N passed, N failed"
	@echo "make figures         the book's figures into figures/ (also make fig-4.2 ...)"
	@echo "make bench           error against run time tables (docs/benchmarks.md)"
	@echo "make bench-scale     cost against particle count, 10^3 to 10^6 (docs/benchmarks.md)"
	@echo "make bench-threads   each mode's speed-up from 1 to 2 threads at 10^5 particles"
	@echo "make flume-geometry  the flume of book 4.2.2 in three set-ups (docs/validation-bingham.md)"
	@echo "make references      regenerate reference/ (the stored outputs the tests diff against; docs/references.md)"

# Debian packages: installed when run as root, otherwise the exact apt-get line is printed.
deps:
	@missing=""; for p in $(DEBS); do \
	  dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    (apt-get install -y --no-install-recommends $$missing || \
	     (apt-get update && apt-get install -y --no-install-recommends $$missing)) || exit 1; \
	  else \
	    echo "missing Debian packages; run:"; \
	    echo "  sudo apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# The demo, a scene run and its pictures need only the pipeline's tools, not the test suite.
TOOLS = discretize fc dlsph plotmove plotstep validate
tools: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target $(TOOLS)

test: build
	cd $(BUILD) && OMP_NUM_THREADS=1 ctest --output-on-failure -j $(JOBS)

run: tools
	@test -f data/$(CASE)/scene.txt || { echo "no scene data/$(CASE)/scene.txt"; exit 1; }
	mkdir -p $(OUT)/$(CASE)
	$(BIN)/discretize data/$(CASE)/scene.txt -o $(OUT)/$(CASE)
	$(BIN)/fc -C $(OUT)/$(CASE)
	$(BIN)/dlsph -C $(OUT)/$(CASE)

plots: tools
	@test -f $(OUT)/$(CASE)/MOVE.MGF || { echo "run it first: make run CASE=$(CASE)"; exit 1; }
	$(BIN)/plotmove -C $(OUT)/$(CASE)
	$(BIN)/plotstep -C $(OUT)/$(CASE) $$(test -f $(OUT)/$(CASE)/FORCE.DAT && echo --force FORCE.DAT)

demo: tools
	$(MAKE) --no-print-directory run CASE=dambreak
	$(MAKE) --no-print-directory plots CASE=dambreak
	$(BIN)/validate martin-moyce $(OUT)/dambreak
	@echo "pictures: $(OUT)/dambreak/frames/ (frame-*.png, move.gif) and $(OUT)/dambreak/plots/"

validate: build
	bench/validate.sh $(BIN) $(OUT)

figures: build
	bench/figures.sh $(BIN) $(OUT) all

fig-%: build
	bench/figures.sh $(BIN) $(OUT) $*

bench: build
	bench/bench.sh $(BIN) $(OUT)/bench

bench-scale: build
	bench/scale.sh $(BIN) $(OUT)/bench-scale

bench-threads: build
	bench/threads.sh $(BIN) $(OUT)/bench-threads

# The flume of book 4.2.2 in three set-ups (docs/validation-bingham.md); FLUME_SPACING=0.01.
flume-geometry: build
	bench/flume-geometry.sh $(BIN) $(OUT)/flume-geometry

references: build
	bench/update_references.sh $(BIN)

clean:
	rm -rf $(BUILD) $(OUT)
