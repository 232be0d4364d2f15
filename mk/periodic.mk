# ---- is it the boundary (make periodic): the paper's study on periodic RVEs -------------------
# The groups and the sweep at the paper's size and prestretch, on the periodic equivalent of each
# network (doc/model.md 2 and 6; runs s*_d*_p*_bcper_*), beside the affine boundary's (make all):
#  - per group and variable, the two boundaries side by side (fn-report boundaries);
#  - the paper's claims judged under both (fn-report compare-boundaries);
#  - the periodic prestretch checked against the clipped one: the orientation tensors of both
#    kinds of network at every seed density and prestretch of the RVE-size calibration grid
#    (fn-report alignment; networks only, no solves).
# The size series under both boundaries is make rve-size BC=periodic.
.PHONY: periodic
PER_NET := $(NET)_bcper
PER_GROUP_SOLS := $(call group_runs_at,$(PER_NET),)
PER_SWEEP_SOLS := $(foreach s,$(SEEDS),$(foreach G,$(SWEEP_G),$(foreach nu,$(SWEEP_NU),$(OUT)/sol/s$(s)_$(PER_NET)_G$(G)_nu$(nu).sol)))
ALIGN_PER := $(foreach d,$(sort $(RVE_CAL_D) $(DENSITY)),$(foreach p,$(RVE_CAL_P),$(foreach s,$(SEEDS),$(OUT)/rve/s$(s)_d$(d)_p$(p)_bcper.net)))
ALIGN_NETS := $(ALIGN_PER:_bcper.net=.net) $(ALIGN_PER)
periodic: $(TAB)/periodic.md $(TAB)/periodic-comparison.md $(TAB)/alignment.md
	@cat $(TAB)/alignment.md
	$(progress_end)
$(eval $(call summarize,$(TAB)/periodic-groups.tsv,$(PER_GROUP_SOLS)))
$(TAB)/periodic-groups-stats.txt: $(TAB)/periodic-groups.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --group-by label --pair-by network --test mean_fibre_stretch --columns $(GROUP_COLUMNS)
$(eval $(call summarize,$(TAB)/periodic-sweep.tsv,$(PER_SWEEP_SOLS)))
$(TAB)/periodic-sweep-grid.txt: $(TAB)/periodic-sweep.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --grid G_Pa,nu_m --columns $(SWEEP_COLUMNS)
$(TAB)/periodic-sweep-stats.txt: $(TAB)/periodic-sweep.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --group-by G_Pa --pair-by none --test poisson \
	  --columns poisson,mean_fibre_stretch --correlate poisson,mean_fibre_stretch
$(TAB)/periodic.md: $(TAB)/groups-stats.txt $(TAB)/periodic-groups-stats.txt $(BIN)/fn-report
	$(fn-report) boundaries $(wordlist 1,2,$^) --output $@
$(TAB)/periodic-comparison.md: $(TAB)/groups.tsv $(TAB)/groups-stats.txt $(TAB)/sweep-grid.txt $(TAB)/sweep-stats.txt $(TAB)/sweep.tsv \
  $(TAB)/periodic-groups.tsv $(TAB)/periodic-groups-stats.txt $(TAB)/periodic-sweep-grid.txt $(TAB)/periodic-sweep-stats.txt $(TAB)/periodic-sweep.tsv \
  data/paper.txt $(GROUPS_FILE) $(BIN)/fn-report
	$(fn-report) compare-boundaries $(wordlist 1,10,$^) --paper data/paper.txt --groups $(GROUPS_FILE) --output $@
$(TAB)/alignment.md: $(ALIGN_NETS) $(call inputs,alignment,$(ALIGN_NETS)) $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) alignment --list $(OUT)/manifests/alignment --output $@
README_BLOCKS += periodic:$(TAB)/periodic-groups-stats.txt periodic-comparison:$(TAB)/periodic-sweep-stats.txt alignment:$(TAB)/alignment.md
