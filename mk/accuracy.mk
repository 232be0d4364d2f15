# ---- accuracy (make accuracy): error against run time -----------------------------------------
# 1. solver tolerance: the groups at tolerances 1e-2 .. 1e-11 against a tight reference (5e-12,
#    near the floor that double precision allows for these networks);
# 2. network size: ~100 to ~10,000 fibres, n networks each, NoAg and HiAg;
# 3. load steps: 1, 2, 4 for the groups (with 8, NoAg network 2 fails: doc/accuracy.md).
.PHONY: accuracy
ACC_TOL ?= 1e-2 1e-3 1e-4 1e-5 1e-6 1e-7 1e-8 1e-9 1e-10 1e-11
ACC_REF := 5e-12
ACC_D ?= 16 40 120 400 1700
ACC_K ?= 1 2 4
group_runs = $(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(call run_stem,$(s),$(call group_G,$(g)),$(NU_M))))
ACC_TOL_SOLS := $(foreach t,$(ACC_TOL) $(ACC_REF),$(foreach r,$(group_runs),$(OUT)/sol/$(r)_t$(t).sol))
ACC_SIZE_SOLS := $(foreach d,$(ACC_D),$(foreach s,$(SEEDS),$(foreach G,$(call group_G,$(BARE)) $(call group_G,$(STIFFEST)),$(OUT)/sol/s$(s)_d$(d)_p$(PRESTRETCH)_G$(G)_nu$(NU_M).sol)))
ACC_K_SOLS := $(foreach k,$(ACC_K),$(foreach r,$(group_runs),$(OUT)/sol/$(r)_k$(k).sol))
ACC := $(OUT)/accuracy
STUDY_FIGURES += accuracy
help.accuracy = error against run time: $(words $(sort $(ACC_TOL_SOLS) $(ACC_SIZE_SOLS) $(ACC_K_SOLS))) solves (make accuracy)
accuracy: $(ACC)/tolerance.txt $(ACC)/size.txt $(ACC)/load-steps.txt $(FIG)/accuracy.png
	@cat $(ACC)/tolerance.txt $(ACC)/size.txt $(ACC)/load-steps.txt | grep -v '^# [a-z]* = '
	$(progress_end)
$(eval $(call summarize,$(ACC)/tolerance.tsv,$(ACC_TOL_SOLS)))
$(ACC)/tolerance.txt: $(ACC)/tolerance.tsv $(BIN)/fn-report
	$(fn-report) accuracy $< --reference $(ACC_REF) --output $@
$(eval $(call summarize,$(ACC)/size.tsv,$(ACC_SIZE_SOLS)))
$(ACC)/size.txt: $(ACC)/size.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --grid seed_density,G_Pa --columns fibres,poisson,sigma_tot_11_Pa,time_solve_s,iterations
$(eval $(call summarize,$(ACC)/load-steps.tsv,$(ACC_K_SOLS)))
$(ACC)/load-steps.txt: $(ACC)/load-steps.tsv $(BIN)/fn-report
	$(fn-report) accuracy $< --reference 1 --output $@
$(FIG)/accuracy.png $(FIG)/accuracy.svg &: figures/accuracy.gp figures/common.gp $(ACC)/tolerance.txt $(ACC)/size.txt $(ACC)/load-steps.txt
	$(call plot,accuracy,accuracy,tol='$(ACC)/tolerance.txt'; size='$(ACC)/size.txt'; steps='$(ACC)/load-steps.txt')
$(TAB)/accuracy-tolerance.md: $(ACC)/tolerance.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) table $< --output $@
$(TAB)/accuracy-load-steps.md: $(ACC)/load-steps.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) table $< --output $@
$(TAB)/accuracy-size.md: $(ACC)/size.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) size $< --output $@
README_BLOCKS += accuracy-tolerance:$(ACC)/tolerance.txt accuracy-load-steps:$(ACC)/load-steps.txt accuracy-size:$(ACC)/size.txt
