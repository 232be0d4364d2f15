# ---- the comparison under each reading of the paper (make readings-control; doc/studies.md) ----
# Each reading of data/readings.txt but the first (this study's) is a variant (mk/variant.mk): its
# fibre modulus, B, fibre radius and side, and its groups' G, the whole study made with them and
# the paper's claims judged beside this study's. A row whose verdict no reading changes is robust
# to how the paper is read; the others depend on the reading (each named with the readings that
# change it).
.PHONY: readings-control
READING_VARIANTS = $(filter-out $(firstword $(data.readings)),$(data.readings))
reading_dir = $(OUT)/variants/reading-$(1)
reading_set = fibre-modulus=$(reading.$(1).E_f_Pa) B=$(reading.$(1).B) fibre-radius=$(reading.$(1).fibre_radius_nm) side=$(reading.$(1).side_um)
readings-control: $(TAB)/readings-control.md
	@cat $<
$(TAB)/readings-control.md: $(foreach r,$(READING_VARIANTS),$(call reading_dir,$(r))/changes.md)
	@mkdir -p $(@D)
	{ $(foreach r,$(READING_VARIANTS),printf -- '- **%s** (%s): ' $(r) '$(call reading_set,$(r)), G = $(reading.$(r).G_LoAg_Pa), $(reading.$(r).G_HiAg_Pa) Pa'; \
	  grep -E '^([0-9]+ verdicts? differs?|No verdict)' $(call reading_dir,$(r))/changes.md;) } >$@.tmp && mv $@.tmp $@
# (each reading's groups file: NoAg without matrix, LoAg and HiAg at the reading's G, this study's nu_m)
$(OUT)/variants/reading-%/changes.md: $(TOOLS) data/readings.txt $(MODEL) $(GROUPS_FILE)
	@mkdir -p $(OUT)/variants
	printf '%s %s %s\n' $(BARE) 0 $(NU_M) $(word 2,$(GROUPS)) $(reading.$*.G_LoAg_Pa) $(NU_M) $(STIFFEST) $(reading.$*.G_HiAg_Pa) $(NU_M) >$(OUT)/variants/reading-$*.groups
	+$(MAKE) --no-print-directory variant VARIANTS=$(OUT)/variants VARIANT=reading-$* SET='$(call reading_set,$*)' GROUPS_FILE=$(OUT)/variants/reading-$*.groups
README_BLOCKS += readings-control:$(TAB)/readings-control.md
