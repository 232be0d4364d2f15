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
# 3. With BC=periodic, the same series on periodic RVEs (doc/model.md 2 and 6: no boundary layer;
#    networks $(OUT)/rve/*_bcper.net), its tables and figure named rve-size-periodic*, and what the
#    two series say side by side (fn-report boundary-answer; figure boundaries): is NoAg's growth
#    with size the affine boundary's? It needs the affine series too, and makes it if absent.
# Not part of make all: the 1e5-fibre NoAg solves take minutes each (doc/performance.md).
.PHONY: rve-size
RVE_D ?= 16 40 120 400 1700 5000 17000
RVE_CAL_D ?= 120 1700 5000
RVE_CAL_P ?= 1.75 2 2.25 2.5
# The periodic series: the same sizes, to ~1e5 fibres, so that both boundaries are compared at the
# same largest size. (Its NoAg ratio is above the affine target over RVE_CAL_P; at lower
# prestretches the periodic NoAg solves do not all converge: at 1.5, 2 of the 5 networks at seed
# density 120 reach no equilibrium in 500 iterations.) Its recalibration stops below the affine
# one's largest density: at 5000, two of the five NoAg solves at prestretch 1.75 end in a saddle
# they cannot leave (doc/studies.md), so the table there would lack two networks.
RVE_PER_D ?= $(RVE_D)
RVE_PER_CAL_D ?= $(filter-out 5000,$(RVE_CAL_D))
RVE_PER_CAL_P ?= $(RVE_CAL_P)
RVE_COLUMNS := fibres,poisson,sigma_tot_11_Pa,nfm_share,time_solve_s,iterations,non_affinity,omega_deformed_11
STUDY_FIGURES += rve-size rve-size-periodic boundaries
# $(eval $(call rve_size_series,TAG,SUFFIX,SIZES,CAL_SIZES,CAL_P)): the series whose networks'
# names end in SUFFIX (empty: the paper's clipped networks; _bcper: periodic) at the seed
# densities SIZES, recalibrated at CAL_SIZES over the prestretches CAL_P, its files named
# rve-size$(TAG)*. (The calibrated density always among the sizes: the fit
# compares it with the fitted limit.)
define rve_size_series
RVE_SIZE_SOLS$(1) := $$(foreach d,$$(sort $(3) $$(DENSITY)),$$(call group_runs_at,d$$(d)_p$$(PRESTRETCH)$(2),))
RVE_CAL_SOLS$(1) := $$(foreach d,$(4),$$(foreach p,$(5),$$(call group_runs_at,d$$(d)_p$$(p)$(2),)))
help.rve-size$(1) = the RVE-size study$(if $(2), on periodic RVEs): $$(words $$(sort $$(RVE_SIZE_SOLS$(1)) $$(RVE_CAL_SOLS$(1)))) solves, some of minutes (make rve-size$(if $(2), BC=periodic))
$$(eval $$(call summarize,$(TAB)/rve-size$(1).tsv,$$(RVE_SIZE_SOLS$(1))))
$(TAB)/rve-size$(1)-grid.txt: $(TAB)/rve-size$(1).tsv $(BIN)/fn-stats
	$$(fn-stats) --input $$< --output $$@ --grid seed_density,G_Pa --columns $(RVE_COLUMNS)
$(TAB)/rve-size$(1)-fit.txt: $(TAB)/rve-size$(1)-grid.txt $(GROUPS_FILE) data/calibration.txt $(BIN)/fn-report
	$$(fn-report) size-fit $$< --groups $(GROUPS_FILE) --recorded data/calibration.txt --output $$@
$(TAB)/rve-size$(1).md: $(TAB)/rve-size$(1)-grid.txt $(GROUPS_FILE) $(BIN)/fn-report
	$$(fn-report) size $$< --groups $(GROUPS_FILE) --output $$@
$(TAB)/rve-size$(1)-fit.md: $(TAB)/rve-size$(1)-fit.txt $(BIN)/fn-report
	$$(fn-report) size-trend $$< --output $$@
$$(eval $$(call summarize,$(TAB)/rve-size$(1)-cal.tsv,$$(RVE_CAL_SOLS$(1))))
$(TAB)/rve-size$(1)-cal-grid.txt: $(TAB)/rve-size$(1)-cal.tsv $(BIN)/fn-stats
	$$(fn-stats) --input $$< --output $$@ --grid G_Pa,seed_density,prestretch --columns fibres,poisson,nfm_share
$(TAB)/rve-size$(1)-calibration.md: $(TAB)/rve-size$(1)-cal-grid.txt $(GROUPS_FILE) data/calibration.txt $(BIN)/fn-report
	$$(fn-report) size-calibration $$< --groups $(GROUPS_FILE) --recorded data/calibration.txt --output $$@
$(FIG)/rve-size$(1).png $(FIG)/rve-size$(1).svg &: figures/rve-size.gp figures/common.gp $(TAB)/rve-size$(1)-grid.txt $(TAB)/rve-size$(1)-fit.txt $(TAB)/rve-size$(1)-cal-grid.txt $(GROUPS_FILE)
	$$(call plot,rve-size,rve-size$(1),grid='$(TAB)/rve-size$(1)-grid.txt'; fits='$(TAB)/rve-size$(1)-fit.txt'; cal='$(TAB)/rve-size$(1)-cal-grid.txt'; densities='$(4)'; \
	  G_lo=$$(group_G.$$(word 2,$$(GROUPS))); G_hi=$$(group_G.$$(STIFFEST)); nu=$$(data.calibration.poisson_target); paper_fibres=$$(paper.fibres_per_network); \
	  lo=$$(paper.nfm_share_loag_pct); hi=$$(paper.nfm_share_hiag_pct); bc='$(if $(2),periodic RVE,affine boundary)')
RVE_SIZE_OUT$(1) := $(TAB)/rve-size$(1).md $(TAB)/rve-size$(1)-fit.md $(TAB)/rve-size$(1)-calibration.md $(FIG)/rve-size$(1).png
README_BLOCKS += rve-size$(1):$(TAB)/rve-size$(1)-grid.txt rve-size$(1)-fit:$(TAB)/rve-size$(1)-fit.txt rve-size$(1)-calibration:$(TAB)/rve-size$(1)-cal-grid.txt
endef
$(eval $(call rve_size_series,,,$$(RVE_D),$$(RVE_CAL_D),$$(RVE_CAL_P)))
$(eval $(call rve_size_series,-periodic,_bcper,$$(RVE_PER_D),$$(RVE_PER_CAL_D),$$(RVE_PER_CAL_P)))

# Is it the boundary: the two series side by side.
help.boundaries = the RVE-size study under both boundaries: Poisson's ratio and the non-affinity against the size (make rve-size BC=periodic)
$(TAB)/boundary-answer.md: $(TAB)/rve-size-grid.txt $(TAB)/rve-size-fit.txt $(TAB)/rve-size-periodic-grid.txt $(TAB)/rve-size-periodic-fit.txt $(GROUPS_FILE) $(BIN)/fn-report
	$(fn-report) boundary-answer $(wordlist 1,4,$^) --groups $(GROUPS_FILE) --output $@
$(FIG)/boundaries.png $(FIG)/boundaries.svg &: figures/boundaries.gp figures/common.gp $(TAB)/rve-size-grid.txt $(TAB)/rve-size-periodic-grid.txt $(GROUPS_FILE)
	$(call plot,boundaries,boundaries,affine='$(TAB)/rve-size-grid.txt'; periodic='$(TAB)/rve-size-periodic-grid.txt'; paper_fibres=$(paper.fibres_per_network))
README_BLOCKS += boundary-answer:$(TAB)/rve-size-periodic-fit.txt

rve-size.affine := $(RVE_SIZE_OUT)
rve-size.periodic := $(RVE_SIZE_OUT-periodic) $(TAB)/boundary-answer.md $(FIG)/boundaries.png
rve-size: $(rve-size.$(BC))
	@cat $(filter %-fit.md %-calibration.md %answer.md,$^)
	$(progress_end)
