# ---- what would reconcile the paper's shares (make sensitivity) ----------------------------
# E_f, A, s and G enter the equilibrium only through G* = G s^2 / (E_f A) (doc/model.md 3): a
# scan of E_f is a scan of G* (tests/pipeline/groups.sh). One input at a time, the three groups on
# every network: E_f (that is, G*), B, the prestretch p and the seed density; for each value the
# NoAg Poisson's ratio (where it can change) and the matrix's share of sigma_11 in LoAg and HiAg,
# against the paper's 3, 3.8 % and 18.6 % (data/paper.txt), and what reconciling them costs. Then
# the readings of the paper (data/readings.txt), a row each, and the calibration under each
# strain measure of Poisson's ratio (from the prestretch scan). The default study is untouched:
# these are runs of their own (fields E, B, R of the stem; other networks for p and d).
SENS_E ?= 3.25e6 6.5e6 9.75e6 13e6 14e6 15e6 16e6 17e6 19.5e6
SENS_B ?= 1 2 3.8 6 10
SENS_P ?= 1.5 2 2.5 3
SENS_D ?= 60 90 120 150
SENS_E_SOLS := $(foreach v,$(SENS_E),$(call group_runs_at,$(NET),_E$(v)))
SENS_B_SOLS := $(foreach v,$(SENS_B),$(call group_runs_at,$(NET),_B$(v)))
SENS_P_SOLS := $(foreach v,$(SENS_P),$(call group_runs_at,d$(DENSITY)_p$(v),))
SENS_D_SOLS := $(foreach v,$(SENS_D),$(call group_runs_at,d$(v)_p$(PRESTRETCH),))
# A reading's runs: NoAg and its two matrix groups on every network, with its E_f, B, radius and side.
READING_SOLS := $(sort $(foreach r,$(data.readings),$(foreach s,$(SEEDS),$(foreach G,0 $(reading.$(r).G_LoAg_Pa) $(reading.$(r).G_HiAg_Pa),\
  $(OUT)/sol/s$(s)_$(NET)_G$(G)_nu$(NU_M)_E$(reading.$(r).E_f_Pa)_B$(reading.$(r).B)_R$(reading.$(r).fibre_radius_nm)_S$(reading.$(r).side_um).sol))))
SENS_COLUMN_E := E_f_Pa
SENS_COLUMN_B := B
SENS_COLUMN_P := prestretch
SENS_COLUMN_D := seed_density
SENS_PARAMS := E B P D
SENS_COLUMNS := poisson,nfm_share,sigma_col_11_Pa,sigma_tot_11_Pa,J,G_star,poisson_log,poisson_green
.PHONY: sensitivity
STUDY_FIGURES += sensitivity
help.sensitivity = the scans of G*, B, p and the seed density: $(words $(sort $(foreach p,$(SENS_PARAMS),$(SENS_$(p)_SOLS)) $(READING_SOLS))) solves (make sensitivity)
sensitivity: $(TAB)/sensitivity.md $(TAB)/readings.md $(TAB)/strain-measures.md $(FIG)/sensitivity.png
	@cat $(filter %.md,$^) | grep -v '^\(|\|$$\)' || true
	$(progress_end)
$(foreach p,$(SENS_PARAMS),$(eval $(call summarize,$(TAB)/sens-$(p).tsv,$(SENS_$(p)_SOLS))))
$(TAB)/sens-%-grid.txt: $(TAB)/sens-%.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --grid G_Pa,$(SENS_COLUMN_$*) --columns $(SENS_COLUMNS)
$(TAB)/sensitivity.md: $(foreach p,$(SENS_PARAMS),$(TAB)/sens-$(p)-grid.txt) data/paper.txt $(GROUPS_FILE) data/readings.txt $(BIN)/fn-report
	$(fn-report) sensitivity $(foreach p,$(SENS_PARAMS),$(TAB)/sens-$(p)-grid.txt) --paper data/paper.txt --groups $(GROUPS_FILE) --readings data/readings.txt --output $@
$(eval $(call summarize,$(TAB)/readings.tsv,$(READING_SOLS)))
$(TAB)/readings-grid.txt: $(TAB)/readings.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --grid E_f_Pa,B,fibre_radius_nm,side_given_um,G_Pa --columns $(SENS_COLUMNS)
$(TAB)/readings.md: $(TAB)/readings-grid.txt data/paper.txt data/readings.txt $(BIN)/fn-report
	$(fn-report) readings $< --paper data/paper.txt --readings data/readings.txt --output $@
$(TAB)/strain-measures.md: $(TAB)/sens-P-grid.txt data/paper.txt $(GROUPS_FILE) $(BIN)/fn-report
	$(fn-report) strain-measures $< --paper data/paper.txt --groups $(GROUPS_FILE) --output $@
$(FIG)/sensitivity.png $(FIG)/sensitivity.svg &: figures/sensitivity.gp figures/common.gp $(foreach p,$(SENS_PARAMS),$(TAB)/sens-$(p)-grid.txt) data/paper.txt data/readings.txt
	$(call plot,sensitivity,sensitivity,e='$(TAB)/sens-E-grid.txt'; b='$(TAB)/sens-B-grid.txt'; p='$(TAB)/sens-P-grid.txt'; d='$(TAB)/sens-D-grid.txt'; \
	  lo=$(paper.nfm_share_loag_pct); hi=$(paper.nfm_share_hiag_pct); nu=$(paper.noag_poisson); E_ref=$(reading.$(firstword $(data.readings)).E_f_Pa); \
	  G_lo=$(group_G.$(word 2,$(GROUPS))); G_hi=$(group_G.$(STIFFEST)); params='$(foreach p,$(SENS_PARAMS),$(SENS_COLUMN_$(p)))')
README_BLOCKS += sensitivity:$(TAB)/sens-E-grid.txt readings:$(TAB)/readings-grid.txt strain-measures:$(TAB)/sens-P-grid.txt
