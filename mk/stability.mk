# ---- stability (make stability): stiff and extreme cases, each converged or failed with why ---------
# A grid over the networks, B, lambda_1, G and nu_m; each case's record is the solver's own
# outcome (fn-solve --outcome: status, reason, iterations, residual, time, the certificate, and a
# converged case's headline numbers), and the table lists every case that did not converge
# (doc/accuracy.md).
.PHONY: stability
STAB_B ?= 0 0.01 3.8 10 30
STAB_L ?= 1.001 1.1 1.5 2.0 0.9
STAB_NU ?= 0 0.1 0.45 0.49 0.499
STAB_G ?= 0 1 110 1310 1e4 1e5
STAB_SEEDS ?= $(SEEDS)
# nu_m is irrelevant without a matrix: G = 0 is run once per (B, lambda_1), with nu_m = 0.1.
STAB_CASES := $(foreach s,$(STAB_SEEDS),$(foreach B,$(STAB_B),$(foreach L,$(STAB_L),$(foreach G,$(STAB_G),\
  $(foreach nu,$(if $(filter 0,$(G)),0.1,$(STAB_NU)),$(OUT)/stability/s$(s)_$(NET)_B$(B)_L$(L)_G$(G)_nu$(nu).case)))))
stability: $(TAB)/stability.tsv $(TAB)/stability.md $(TAB)/stability-collapse.md
	@head -n 1 $(TAB)/stability.md
	$(progress_end)
# (The case is its outcome; the solution itself is not kept. Exit 1 with the outcome written is a
# case that found no minimum, recorded as such; anything else, bad usage or input or an exit 1
# that wrote no outcome, is an error of the grid.)
$(OUT)/stability/%.case: $$(call rve_of,$$*) $(SOLVER) $(MODEL)
	@mkdir -p $(@D)
	$(solve) --output $@.sol.tmp --outcome $@ 2>$@.err || { s=$$?; [ $$s -eq 1 ] && [ -f $@ ] || { cat $@.err >&2; rm -f $@.err $@.sol.tmp; exit $$(( s > 1 ? s : 2 )); }; }; rm -f $@.err $@.sol.tmp
	@echo "stability: $$(ls $(@D) | grep -c '\.case$$')/$(words $(STAB_CASES)) cases done" >&2
# (the cases' list is their manifest, written when the makefile is read: more than a command line holds)
$(TAB)/stability.tsv: $(STAB_CASES) $(call inputs,stability,$(STAB_CASES)) $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) cases --list $(OUT)/manifests/stability --output $@
$(TAB)/stability.md: $(TAB)/stability.tsv $(BIN)/fn-report
	$(fn-report) stability $< --output $@
# The cases that collapsed without matrix, again with a weak one (G = 100, 10, 1 Pa).
$(TAB)/stability-collapse.tsv: $(TAB)/stability.tsv pipeline/collapse-evidence.sh $(SOLVER) $(BIN)/fn-summarize $(BIN)/fn-report
	$(call step,fn-solve)pipeline/collapse-evidence.sh $< $(OUT)/rve $(NET) $@ $(BIN) -- $(RUN) $(BIN)/fn-solve $(SOLVE_FLAGS) --nu-m $(NU_M)
$(TAB)/stability-collapse.md: $(TAB)/stability-collapse.tsv $(BIN)/fn-report
	$(fn-report) table $< --output $@
README_BLOCKS += stability:$(TAB)/stability.tsv stability-collapse:$(TAB)/stability-collapse.tsv
