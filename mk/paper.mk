# ---- the paper's study (make all): the groups (Figs. 3-5), the sweep (Figs. 6-7), their tables -----
.PHONY: groups sweep figures tables solves
all: groups sweep figures tables
	$(progress_end)

# The groups: every network x NoAg/LoAg/HiAg (data/groups.txt, or GROUPS_FILE), with per-fibre output.
group_stem = s$(2)_$(NET)_G$(call group_G,$(1))_nu$(group_nu.$(1))
# The groups on network $(1) (e.g. d120_p2.5) of every seed, as out/sol runs with the stem suffix $(2).
group_runs_at = $(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(OUT)/sol/s$(s)_$(1)_G$(call group_G,$(g))_nu$(NU_M)$(2).sol))
GROUP_SOLS := $(foreach g,$(GROUPS),$(foreach s,$(SEEDS),$(OUT)/fib/$(call group_stem,$(g),$(s)).sol))
GROUP_FIBS := $(GROUP_SOLS:.sol=.fib)
# Described per group: the paper's variables (Figs. 3-5), the stresses per reference volume, the
# matrix's mean and lateral stresses (Fig. 8's mechanism) and the other strain measures.
GROUP_COLUMNS := poisson,J,sigma_col_11_Pa,sigma_nfm_11_Pa,sigma_tot_11_Pa,nfm_share,mean_fibre_stretch
GROUP_COLUMNS := $(GROUP_COLUMNS),sigmaV0_col_11_Pa,sigmaV0_nfm_11_Pa,sigmaV0_tot_11_Pa,pressure_nfm_Pa,pressure_vol_nfm_Pa
GROUP_COLUMNS := $(GROUP_COLUMNS),sigma_nfm_22_Pa,sigma_nfm_33_Pa,sigma_col_lateral_Pa,poisson_log,poisson_green
# ... and the kinematics against the affine motion, the orientation before and after (model.md 6)
GROUP_COLUMNS := $(GROUP_COLUMNS),mean_fibre_stretch_weighted,affine_mean_fibre_stretch,compression_fraction
GROUP_COLUMNS := $(GROUP_COLUMNS),affine_compression_fraction,non_affinity,omega_reference_11,omega_deformed_11,omega_affine_11
GROUP_COLUMNS := $(GROUP_COLUMNS),interior_degree,unstretched_fraction,affine_unstretched_fraction
groups: $(TAB)/groups.tsv $(TAB)/groups-stats.txt
	$(progress_end)
$(eval $(call summarize,$(TAB)/groups.tsv,$(GROUP_SOLS)))
$(TAB)/groups-stats.txt: $(TAB)/groups.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --group-by label --pair-by network --test mean_fibre_stretch --columns $(GROUP_COLUMNS)

# The sweep: every network x G x nu_m (data/sweep.txt). SWEEP_CHAIN=1 chains its solves along
# nu_m: each (network, G) solved at the first nu_m from the stress-free reference, and at each next
# nu_m from the previous one's equilibrium (fn-solve --initial): fewer Newton iterations and, at
# the matrix groups' G, the same answer (to 1e-8, tests/pipeline/sweep_chain.sh). With a weaker
# matrix the minimum need not be unique (doc/performance.md), so the default solves every point
# from the reference, each independent of the others.
SWEEP_CHAIN ?= 0
$(eval $(call chain,chain,nu,$(SWEEP_NU)))
SWEEP_DIR := $(if $(filter 1,$(SWEEP_CHAIN)),chain,sol)
SWEEP_SOLS := $(foreach s,$(SEEDS),$(foreach G,$(SWEEP_G),$(foreach nu,$(SWEEP_NU),$(OUT)/$(SWEEP_DIR)/s$(s)_$(NET)_G$(G)_nu$(nu).sol)))
# (per current volume and, sigmaV0_, per reference volume: the two readings of Eq. 2; the matrix's
# mean and lateral stresses: Fig. 8's mechanism)
SWEEP_COLUMNS := sigma_nfm_11_Pa,sigma_col_11_Pa,sigma_tot_11_Pa,poisson,mean_fibre_stretch,J
SWEEP_COLUMNS := $(SWEEP_COLUMNS),sigmaV0_nfm_11_Pa,sigmaV0_col_11_Pa,sigmaV0_tot_11_Pa,pressure_nfm_Pa,pressure_vol_nfm_Pa,sigma_nfm_22_Pa
SWEEP_COLUMNS := $(SWEEP_COLUMNS),sigma_nfm_33_Pa,sigma_col_lateral_Pa,poisson_log,poisson_green,lambda1
SWEEP_COLUMNS := $(SWEEP_COLUMNS),non_affinity,affine_mean_fibre_stretch,omega_reference_11,omega_deformed_11,omega_affine_11
sweep: $(TAB)/sweep.tsv $(TAB)/sweep-grid.txt $(TAB)/sweep-stats.txt
	$(progress_end)
$(eval $(call summarize,$(TAB)/sweep.tsv,$(SWEEP_SOLS)))
$(TAB)/sweep-grid.txt: $(TAB)/sweep.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --grid G_Pa,nu_m --columns $(SWEEP_COLUMNS)
$(TAB)/sweep-stats.txt: $(TAB)/sweep.tsv $(BIN)/fn-stats
	$(fn-stats) --input $< --output $@ --group-by G_Pa --pair-by none --test poisson \
	  --columns poisson,mean_fibre_stretch --correlate poisson,mean_fibre_stretch
SOLVES := $(GROUP_SOLS) $(SWEEP_SOLS)
solves: $(SOLVES)
	$(progress_end)

# ---- figures (gnuplot; PNG for the README, SVG as the vector format) ---------------------------
# Figs. 6-8 zoom on G up to the softer matrix group's (the paper's G <= 110 Pa panels).
FIG6_ZOOM_G = $(group_G.$(word 2,$(GROUPS)))
FIGURES := fig1b fig3 fig4 fig5 fig6 fig6-v0 fig7 pressure kinematics
figures: $(foreach f,$(FIGURES),$(FIG)/$(f).png)
	$(progress_end)
FIG4_FIBS := $(foreach g,$(GROUPS),$(OUT)/fib/$(call group_stem,$(g),$(FIRST)).fib)
fibs_of = $(foreach s,$(SEEDS),$(OUT)/fib/$(call group_stem,$(1),$(s)).fib)
# What each figure shows and the runs it needs (make help).
help.fig1b = one RVE network: 1 group solve
help.fig3 = Poisson's ratio, stress and the matrix's share per group: the $(words $(GROUP_SOLS)) group solves
help.fig4 = network $(FIRST) deformed in each group: $(words $(FIG4_FIBS)) group solves
help.fig5 = fibre-stretch distributions per group: the $(words $(GROUP_SOLS)) group solves
help.fig6 = stresses over (G, nu_m): the $(words $(SWEEP_SOLS)) sweep solves
help.fig6-v0 = the same per reference volume: the $(words $(SWEEP_SOLS)) sweep solves
help.fig7 = Poisson's ratio and fibre stretch over (G, nu_m): the $(words $(SWEEP_SOLS)) sweep solves
help.pressure = the matrix's pressure and the network's lateral stress (Fig. 8): the $(words $(SWEEP_SOLS)) sweep solves
help.kinematics = the network against the affine motion, and the reorientation: the $(words $(GROUP_SOLS)) group solves and the $(words $(SWEEP_SOLS)) sweep solves

# The tables each figure plots: committed in figures/data/ (make figure-data, on purpose when a
# result changes), against which make verify compares a regenerated study.
plots.fig1b = $(word 1,$(FIG4_FIBS))
plots.fig3 = $(TAB)/groups-stats.txt
plots.fig4 = $(FIG4_FIBS)
plots.fig5 = $(GROUP_FIBS) $(TAB)/groups-stats.txt
plots.fig6 = $(TAB)/sweep-grid.txt
plots.fig6-v0 = $(TAB)/sweep-grid.txt
plots.fig7 = $(TAB)/sweep-grid.txt $(TAB)/sweep.tsv $(TAB)/sweep-stats.txt
plots.pressure = $(TAB)/sweep-grid.txt
plots.kinematics = $(GROUP_FIBS) $(TAB)/sweep-grid.txt
FIGURE_DATA = $(sort $(foreach f,$(FIGURES),$(plots.$(f))))
.PHONY: figure-data print-figure-data
figure-data: $(FIGURE_DATA)
	@mkdir -p figures/data
	@for f in $(FIGURE_DATA); do $(fn-report) mask $$f --output figures/data/$${f##*/}.tmp && mv figures/data/$${f##*/}.tmp figures/data/$${f##*/}; done
	@echo "figure-data: $(words $(FIGURE_DATA)) tables in figures/data"
print-figure-data:
	@echo $(FIGURE_DATA)

$(FIG)/fig1b.png $(FIG)/fig1b.svg &: figures/fig1b.gp figures/common.gp $$(word 1,$$(FIG4_FIBS)) $$(call inputs,fig1b,$$(word 1,$$(FIG4_FIBS)))
	$(call plot,fig1b,fig1b,fib='$(word 1,$(FIG4_FIBS))')

$(FIG)/fig3.png $(FIG)/fig3.svg &: figures/fig3.gp figures/common.gp $(TAB)/groups-stats.txt
	$(call plot,fig3,fig3,stats='$(TAB)/groups-stats.txt')

$(FIG)/fig4.png $(FIG)/fig4.svg &: figures/fig4.gp figures/common.gp $(FIG4_FIBS) $(call inputs,fig4,$(FIG4_FIBS))
	$(call plot,fig4,fig4,f1='$(word 1,$(FIG4_FIBS))'; f2='$(word 2,$(FIG4_FIBS))'; f3='$(word 3,$(FIG4_FIBS))'; seed='$(FIRST)')

$(FIG)/fig5.png $(FIG)/fig5.svg &: figures/fig5.gp figures/common.gp $(GROUP_FIBS) $(call inputs,fig5,$(GROUP_FIBS)) $(TAB)/groups-stats.txt
	$(call plot,fig5,fig5,stats='$(TAB)/groups-stats.txt'; $(foreach i,1 2 3,fibs$(i)='$(call fibs_of,$(word $(i),$(GROUPS)))';))

$(FIG)/fig6.png $(FIG)/fig6.svg &: figures/fig6.gp figures/common.gp $(TAB)/sweep-grid.txt
	$(call plot,fig6,fig6,grid='$(TAB)/sweep-grid.txt'; zoom=$(FIG6_ZOOM_G))

# Fig. 6 under the other reading of Eq. 2: the same force sums per reference volume.
$(FIG)/fig6-v0.png $(FIG)/fig6-v0.svg &: figures/fig6.gp figures/common.gp $(TAB)/sweep-grid.txt
	$(call plot,fig6,fig6-v0,grid='$(TAB)/sweep-grid.txt'; zoom=$(FIG6_ZOOM_G); stress='sigmaV0_')

$(FIG)/fig7.png $(FIG)/fig7.svg &: figures/fig7.gp figures/common.gp $(TAB)/sweep-grid.txt $(TAB)/sweep.tsv $(TAB)/sweep-stats.txt
	$(call plot,fig7,fig7,grid='$(TAB)/sweep-grid.txt'; zoom=$(FIG6_ZOOM_G); runs='$(TAB)/sweep.tsv'; sstats='$(TAB)/sweep-stats.txt')

# Fig. 8's mechanism: the matrix's pressure and the network's lateral stress over the sweep.
$(FIG)/pressure.png $(FIG)/pressure.svg &: figures/pressure.gp figures/common.gp $(TAB)/sweep-grid.txt
	$(call plot,pressure,pressure,grid='$(TAB)/sweep-grid.txt'; zoom=$(FIG6_ZOOM_G))

# The network against the affine motion (fibre-stretch distributions per group), and how far the
# fibres turn towards the load over the sweep (model.md 6).
$(FIG)/kinematics.png $(FIG)/kinematics.svg &: figures/kinematics.gp figures/common.gp $(GROUP_FIBS) $(call inputs,kinematics,$(GROUP_FIBS)) $(TAB)/sweep-grid.txt
	$(call plot,kinematics,kinematics,grid='$(TAB)/sweep-grid.txt'; $(foreach i,1 2 3,fibs$(i)='$(call fibs_of,$(word $(i),$(GROUPS)))';))

# ---- tables for the README ---------------------------------------------------------------------
# (make verify compares each with its block in README.md or doc/*.md: make print-tables)
TABLES := $(TAB)/groups.md $(TAB)/pressure.md $(TAB)/kinematics.md $(TAB)/stats.md $(TAB)/sweep.md $(TAB)/comparison.md $(TAB)/comparison-brief.md \
  $(TAB)/headline.md $(TAB)/parameters.md
tables: $(TABLES)
	$(progress_end)
.PHONY: print-tables
print-tables:
	@echo $(notdir $(basename $(TABLES)))
$(TAB)/parameters.md: $(BIN)/fn-report
	@mkdir -p $(@D)
	$(fn-report) parameters --output $@
$(TAB)/groups.md: $(TAB)/groups-stats.txt $(BIN)/fn-report
	$(fn-report) groups $< --output $@
$(TAB)/pressure.md: $(TAB)/groups-stats.txt $(BIN)/fn-report
	$(fn-report) pressure $< --output $@
$(TAB)/kinematics.md: $(TAB)/groups-stats.txt $(BIN)/fn-report
	$(fn-report) kinematics $< --output $@
$(TAB)/stats.md: $(TAB)/groups-stats.txt $(BIN)/fn-report
	$(fn-report) tests $< --output $@
$(TAB)/sweep.md: $(TAB)/sweep-grid.txt $(BIN)/fn-report
	$(fn-report) sweep $< --output $@
# The comparison in full (doc/results.md), with short cells (the README's table) and its headline
# (the README's first screen): one run, its resampled verdicts computed once.
$(TAB)/comparison.md $(TAB)/comparison-brief.md $(TAB)/headline.md &: $(TAB)/groups.tsv $(TAB)/groups-stats.txt $(TAB)/sweep-grid.txt $(TAB)/sweep-stats.txt $(TAB)/sweep.tsv data/paper.txt $(GROUPS_FILE) $(BIN)/fn-report
	$(fn-report) compare $(wordlist 1,5,$^) --paper data/paper.txt --groups $(GROUPS_FILE) --brief $(TAB)/comparison-brief.md --headline $(TAB)/headline.md --output $(TAB)/comparison.md
