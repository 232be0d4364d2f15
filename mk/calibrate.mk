# ---- calibration (make calibrate): NoAg over seed density x prestretch --------------------------
# The paper chose the seed count so that NoAg's Poisson's ratio matched experiment (~3) with ~700
# fibres; its alignment constant is an open question. NoAg on every network over CAL_D x CAL_P,
# and the cell of the fibre-count range nearest the target (fn-report calibration; the rule's
# values in data/calibration.txt), also as the other strain measures would have it.
.PHONY: calibrate
CAL_D ?= 60 80 100 120 150
CAL_P ?= 1.5 2 2.5 3
CAL_SOLS := $(foreach d,$(CAL_D),$(foreach p,$(CAL_P),$(foreach s,$(SEEDS),$(OUT)/sol/s$(s)_d$(d)_p$(p)_G$(call group_G,$(BARE))_nu$(NU_M).sol)))
STUDY_FIGURES += calibration
help.calibration = the calibration: $(words $(CAL_SOLS)) NoAg solves (make calibrate)
calibrate: $(OUT)/calibrate/verdict.txt $(FIG)/calibration.png
	@cat $<
	$(progress_end)
$(eval $(call summarize,$(OUT)/calibrate/runs.tsv,$(CAL_SOLS)))
$(OUT)/calibrate/grid.txt: $(OUT)/calibrate/runs.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --grid seed_density,prestretch --columns fibres,poisson,side_um,omega_11,poisson_log,poisson_green
$(OUT)/calibrate/verdict.txt: $(OUT)/calibrate/grid.txt data/calibration.txt $(BIN)/fn-report
	$(fn-report) calibration $< --recorded data/calibration.txt --output $@
$(TAB)/calibration.md: $(OUT)/calibrate/verdict.txt $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) text $< --output $@
README_BLOCKS += calibration:$(OUT)/calibrate/verdict.txt
$(FIG)/calibration.png $(FIG)/calibration.svg &: figures/calibration.gp figures/common.gp $(OUT)/calibrate/grid.txt data/calibration.txt
	$(call plot,calibration,calibration,grid='$(OUT)/calibrate/grid.txt'; density=$(DENSITY); prestretch=$(PRESTRETCH); densities='$(CAL_D)'; \
	  fibres=$(paper.fibres_per_network); nu=$(paper.noag_poisson))
