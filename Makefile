# The front door: thin targets over CMake. `make run` and `make test` do all the set-up.
BUILD      ?= build
ASAN_BUILD ?= build-asan
FUZZ_BUILD ?= build-fuzz
JOBS       ?= 2
RESULTS    ?= results

.PHONY: all deps deps-peers bench-peers build build-compute test run sweep leaderboard tune \
        tune-lqr pareto asan bench bench-instr fuzz format docs check-docs clean

all: build

deps:
	@bash scripts/deps.sh

# Scilab (scilab-cli) and GNU Octave for `make bench-peers`; not part of `make deps`/`make test`.
deps-peers:
	@bash scripts/deps-peers.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

# Everything but render/ (no OSMesa, no FFmpeg): what a compute node running shards needs.
build-compute: deps
	cmake -S . -B build-compute -DCMAKE_BUILD_TYPE=Release -DRFPT_WITH_RENDER=OFF
	cmake --build build-compute -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)
	@bash scripts/fuzz.sh $(FUZZ_BUILD) 20

# The scenario parser under libFuzzer (clang, ASan + UBSan) for 60 s; `make test` runs 20 s.
fuzz: deps
	@bash scripts/fuzz.sh $(FUZZ_BUILD) 60

run: build
	@bash scripts/run.sh $(BUILD) $(RESULTS)

# The shipped sweeps in full (sweeps/*.toml but the quick one; minutes on 2 cores), each
# resumable: an interrupted `make sweep` continues where it stopped.
sweep: build
	@bash scripts/sweeps.sh $(BUILD) $(RESULTS)

# Method §10.1's leaderboard on the paper's plant and the arm (sweeps/leaderboard-<plant>.toml:
# every scenario of the plant × every controller × 10 replicates, default gains), resumable;
# writes $(RESULTS)/leaderboard/<plant>/leaderboard.{json,md} and its figures.
leaderboard: build
	@bash scripts/leaderboard.sh $(BUILD) $(RESULTS)

# Fair tuning (method §11): all 7 controllers on `disturbed`, budget 60, 3 replicates, 5 s runs;
# writes $(RESULTS)/tuned/. The shipped scenarios/tuned/*.toml are its gain files.
tune: build
	$(BUILD)/bin/rfptbench tune -s disturbed --budget 60 --replicates 3 --duration 5 \
	  --jobs $(JOBS) --out $(RESULTS)/tuned
	/usr/bin/python3 tools/tune_figures.py $(RESULTS)/tuned

# Cost-aware tuning (method §10.2): the same search under ise/T + rho effort/T at the shipped
# rho = 1e-5 m²/N² (scenarios/tuned/README.md says why); scenarios/tuned/lqr/ are its files.
tune-lqr: build
	$(BUILD)/bin/rfptbench tune -s disturbed --objective lqr --rho 1e-5 --budget 60 \
	  --replicates 3 --duration 5 --jobs $(JOBS) --out $(RESULTS)/tuned-lqr
	/usr/bin/python3 tools/tune_figures.py $(RESULTS)/tuned-lqr

# The Pareto fronts behind that choice: one tuning per rho = 1e-9 … 1e-3, held out on disturbed.
pareto: build
	$(BUILD)/bin/rfptbench tune -s disturbed --pareto log:1e-9:1e-3:7 --budget 60 --replicates 3 \
	  --duration 5 --evaluate none --jobs $(JOBS) --out $(RESULTS)/pareto
	/usr/bin/python3 tools/pareto_figure.py $(RESULTS)/pareto

asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRFPT_SANITIZE=ON
	cmake --build $(ASAN_BUILD) -j$(JOBS)
	cd $(ASAN_BUILD) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	  ctest --output-on-failure -j$(JOBS)

bench: build
	@bash scripts/bench.sh $(BUILD) $(RESULTS)

# The paper's kind of Scilab loop and an Octave one (bench/peers/) beside `rfptbench run`, same
# scenario, interleaved: results/bench-peers.{json,md}. Needs `make deps-peers`.
bench-peers: build
	/usr/bin/python3 tools/bench_peers.py --rfptbench $(BUILD)/bin/rfptbench --out $(RESULTS)

# Instruction counts per cycle under Callgrind: results/bench-instr.{json,md}.
bench-instr: build
	RFPTBENCH_PLUGINS=$(BUILD)/bench/bench_ct_plugin.so \
	  /usr/bin/python3 tools/bench_instr.py $(BUILD)/bin/instr_bench $(RESULTS)

# The README's gain table rewritten from `rfptbench describe --json` (a test checks it and the
# names of keys, metrics and trace columns in README.md and docs/method.md).
docs: build
	/usr/bin/python3 tools/doc_tables.py --write --rfptbench $(BUILD)/bin/rfptbench

# No comment or document names a file, README section or method section that is not there.
check-docs:
	/usr/bin/python3 tools/check_docs_refs.py

format:
	clang-format -i --style=Google $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) build-compute
