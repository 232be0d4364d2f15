# ---- tests, the reproducibility check, fuzzing (doc/testing.md) ----------------------------------
.PHONY: test reference verify verify-bytes fuzz fuzz-merge
# (its time, kept in $(OUT)/times/test as make help's other times are, is the README's)
test: $(TOOLS) $(BUILD)/deps-test.stamp
	@date +%s.%N >$(BUILD)/test.start
	cmake --build $(BUILD) -j$(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)
	@mkdir -p $(OUT)/times && awk -v t0=$$(cat $(BUILD)/test.start) -v t=$$(date +%s.%N) -v n=$$(cd $(BUILD) && ctest -N | sed -n 's/^Total Tests: //p') -v d=$$(date +%F) \
	  'BEGIN { print t - t0 " " n " " d }' >$(OUT)/times/test.tmp && mv $(OUT)/times/test.tmp $(OUT)/times/test
	@echo "make test: unit and pipeline tests passed"
# The README's line: how long the last make test took here.
$(TAB)/test-time.md: $(OUT)/times/test
	@mkdir -p $(@D)
	awk '{ printf "make test: %.0f s for its %d tests (2 cores; the tools built; %s)\n", $$1, $$2, $$3 }' $< >$@.tmp && mv $@.tmp $@
README_BLOCKS += test-time:$(OUT)/times/test

# What the tests need beside the tools (pipeline/install-deps.sh test: VTK's Python reader).
$(BUILD)/deps-test.stamp: pipeline/install-deps.sh $(BUILD)/deps.stamp
	pipeline/install-deps.sh test
	@touch $@

# The reduced study's key numbers, which make test checks: update them only on purpose.
# (the study of tests/pipeline/reduced.sh, declared there once; its OUT is $(OUT)/reduced/out)
reference: $(TOOLS)
	rm -rf $(OUT)/reduced
	bash -c 'source tests/pipeline/reduced.sh && study_args $(OUT)/reduced && $(MAKE) -s "$${REDUCED[@]}" groups sweep tables'
	@mkdir -p tests/reference
	$(fn-report) key-numbers $(addprefix $(OUT)/reduced/out/tables/,groups-stats.txt sweep-grid.txt sweep-stats.txt) --output tests/reference/reduced.txt

# make verify: the whole study regenerated from raw seeds into a scratch folder and compared
# with what the repository holds (pipeline/verify.sh), as a user's CI runs it: the figures' data
# and the README's tables within a tolerance, the verdicts exactly; make verify-bytes compares
# the figures' bytes as well (they hold only on the same gnuplot, cairo and fonts).
VERIFY_DIR ?= $(BUILD)/verify
verify: $(TOOLS)
	pipeline/verify.sh $(VERIFY_DIR)
verify-bytes: $(TOOLS)
	VERIFY_BYTES=1 pipeline/verify.sh $(VERIFY_DIR)

# ---- fuzzing (make fuzz): every reader under libFuzzer + AddressSanitizer, FUZZ_SECONDS each ----
# The library itself is instrumented (CMakeLists.txt), so the edges counted are the readers'.
# Grown corpora land in tests/fuzz/<reader>/corpus (replayed by make test), crashes in crashers/;
# make fuzz-merge minimises each corpus to the inputs that reach distinct edges (libFuzzer -merge).
FUZZ_SECONDS ?= 60
FUZZ_READERS := $(notdir $(patsubst %/,%,$(wildcard tests/fuzz/*/)))  # a folder per reader
FUZZ_BUILD := cmake -S . -B $(BUILD)-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFIBNET_FUZZ=ON >/dev/null && \
  cmake --build $(BUILD)-fuzz -j$(JOBS) $(foreach r,$(FUZZ_READERS),--target fuzz_$(r))
fuzz: $(BUILD)/deps.stamp
	pipeline/install-deps.sh fuzz
	CC=clang CXX=clang++ $(FUZZ_BUILD)
	@mkdir -p $(OUT)/fuzz
	for r in $(FUZZ_READERS); do \
	  mkdir -p tests/fuzz/$$r/corpus tests/fuzz/$$r/crashers && \
	  $(BUILD)-fuzz/stage/fuzz_$$r -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -print_final_stats=1 \
	    -artifact_prefix=tests/fuzz/$$r/crashers/ tests/fuzz/$$r/corpus >$(OUT)/fuzz/$$r.log 2>&1 || exit 1; \
	  printf '%-9s %s\n' $$r "$$(grep -E '^#[0-9]+.*(DONE|pulse)' $(OUT)/fuzz/$$r.log | tail -n 1)"; \
	done | tee $(OUT)/fuzz/summary.txt
$(TAB)/fuzz.md: $(OUT)/fuzz/summary.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += fuzz:$(OUT)/fuzz/summary.txt
fuzz-merge: $(BUILD)/deps.stamp
	pipeline/install-deps.sh fuzz
	CC=clang CXX=clang++ $(FUZZ_BUILD)
	for r in $(FUZZ_READERS); do \
	  rm -rf tests/fuzz/$$r/merged && mkdir -p tests/fuzz/$$r/merged && \
	  $(BUILD)-fuzz/stage/fuzz_$$r -merge=1 -max_len=4096 tests/fuzz/$$r/merged tests/fuzz/$$r/corpus >/dev/null 2>&1 && \
	  rm -rf tests/fuzz/$$r/corpus && mv tests/fuzz/$$r/merged tests/fuzz/$$r/corpus && \
	  echo "$$r: $$(ls tests/fuzz/$$r/corpus | wc -l) inputs" || exit 1; \
	done
