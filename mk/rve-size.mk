# ---- is ~700 fibres enough (make rve-size) ---------------------------------------------------
# In this model the seed density sets the size of the RVE, not the fineness of the network: the
# physical side follows from the collagen volume fraction (doc/model.md 3), s ~ D^(1/3), so the
# cells keep their physical size and a denser network is a larger piece of the same gel.
# 1. The three groups on every network at each density of RVE_D (~120 to ~1e5 fibres), the trend
#    in the fibre count fitted per group (fn-report size-fit: a limit a + b n^(-1/3), and a drift
#    a + b ln n).
# 2. The calibration redone at larger sizes (RVE_CAL_D): the three groups over the prestretches
#    RVE_CAL_P, the prestretch at which the NoAg Poisson's ratio is ~3 there and the matrix
#    groups' shares at it (fn-report size-calibration).
# Not part of make all: the 1e5-fibre NoAg solves take minutes each (doc/performance.md).
.PHONY: rve-size
RVE_D ?= 16 40 120 400 1700 5000 17000
RVE_CAL_D ?= 120 1700 5000
RVE_CAL_P ?= 1.75 2 2.25 2.5
# (the calibrated density among them always: the fit compares it with the fitted limit)
RVE_SIZE_SOLS := $(foreach d,$(sort $(RVE_D) $(DENSITY)),$(call group_runs_at,d$(d)_p$(PRESTRETCH),))
RVE_CAL_SOLS := $(foreach d,$(RVE_CAL_D),$(foreach p,$(RVE_CAL_P),$(call group_runs_at,d$(d)_p$(p),)))
RVE_COLUMNS := fibres,poisson,sigma_tot_11_Pa,nfm_share,time_solve_s,iterations
STUDY_FIGURES += rve-size
help.rve-size = the RVE-size study: $(words $(sort $(RVE_SIZE_SOLS) $(RVE_CAL_SOLS))) solves, some of minutes (make rve-size)
rve-size: $(TAB)/rve-size.md $(TAB)/rve-size-fit.md $(TAB)/rve-size-calibration.md $(FIG)/rve-size.png
	@cat $(TAB)/rve-size-fit.md $(TAB)/rve-size-calibration.md
$(eval $(call summarize,$(TAB)/rve-size.tsv,$(RVE_SIZE_SOLS)))
$(TAB)/rve-size-grid.txt: $(TAB)/rve-size.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid seed_density,G_Pa --columns $(RVE_COLUMNS)
$(TAB)/rve-size-fit.txt: $(TAB)/rve-size-grid.txt data/groups.txt data/calibration.txt $(BIN)/fn-report
	$(REPORT) size-fit $< --groups data/groups.txt --recorded data/calibration.txt --output $@
$(TAB)/rve-size.md: $(TAB)/rve-size-grid.txt data/groups.txt $(BIN)/fn-report
	$(REPORT) size $< --groups data/groups.txt --output $@
$(TAB)/rve-size-fit.md: $(TAB)/rve-size-fit.txt $(BIN)/fn-report
	$(REPORT) size-trend $< --output $@
$(eval $(call summarize,$(TAB)/rve-size-cal.tsv,$(RVE_CAL_SOLS)))
$(TAB)/rve-size-cal-grid.txt: $(TAB)/rve-size-cal.tsv $(BIN)/fn-stats
	$(BIN)/fn-stats --input $< --output $@ --grid G_Pa,seed_density,prestretch --columns fibres,poisson,nfm_share
$(TAB)/rve-size-calibration.md: $(TAB)/rve-size-cal-grid.txt data/groups.txt data/calibration.txt $(BIN)/fn-report
	$(REPORT) size-calibration $< --groups data/groups.txt --recorded data/calibration.txt --output $@
$(FIG)/rve-size.png $(FIG)/rve-size.svg &: figures/rve-size.gp figures/common.gp $(TAB)/rve-size-grid.txt $(TAB)/rve-size-fit.txt $(TAB)/rve-size-cal-grid.txt data/groups.txt
	$(call plot,rve-size,rve-size,grid='$(TAB)/rve-size-grid.txt'; fits='$(TAB)/rve-size-fit.txt'; cal='$(TAB)/rve-size-cal-grid.txt'; densities='$(RVE_CAL_D)'; \
	  G_lo=$(group_G.$(word 2,$(GROUPS))); G_hi=$(group_G.$(STIFFEST)); nu=$(data.calibration.poisson_target); paper_fibres=$(paper.fibres_per_network); \
	  lo=$(paper.nfm_share_loag_pct); hi=$(paper.nfm_share_hiag_pct))
README_BLOCKS += rve-size:$(TAB)/rve-size-grid.txt rve-size-fit:$(TAB)/rve-size-fit.txt rve-size-calibration:$(TAB)/rve-size-cal-grid.txt
