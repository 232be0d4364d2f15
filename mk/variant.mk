# ---- variants (make variant): the study with other parameters, beside this one (doc/variants.md) ---
# make variant VARIANT=NAME SET='KEY=VALUE ...' [STUDY=all] [MODEL=FILE] [GROUPS_FILE=FILE]
#   1. $(VARIANTS)/NAME/model.txt: MODEL's values (data/model.txt's: the parameter table's) with
#      SET's on top, each a parameter of the table and in its range (fn-report model-config);
#   2. make STUDY with that model and GROUPS_FILE into $(VARIANTS)/NAME/out and .../figures, with
#      every other variable as given (SEEDS, DENSITY, ...);
#   3. the same STUDY of this study (data/'s model and groups) into $(OUT), made if missing;
#   4. $(VARIANTS)/NAME/changes.md: the paper's claims judged under both, and the groups side by
#      side (fn-report variant), printed at the end.
# Nothing in $(OUT), $(FIG) or data/ is changed by the variant; $(VARIANTS) is not tracked by git.
.PHONY: variant
VARIANTS := variants
VARIANT :=
SET :=
STUDY := all
VDIR = $(VARIANTS)/$(VARIANT)
ifneq ($(filter variant,$(MAKECMDGOALS)),)
$(if $(VARIANT),,$(error make variant: VARIANT=NAME is required (its folder: $(VARIANTS)/NAME)))
$(foreach v,VARIANTS VARIANT,$(call check_path,$(v)))
$(if $(findstring /,$(VARIANT)),$(call refuse,VARIANT,a name, not a path (the folder is $(VARIANTS)/NAME)))
$(if $(or $(SET),$(filter-out data/model.txt,$(MODEL)),$(filter-out data/groups.txt,$(GROUPS_FILE))),,\
  $(error make variant: nothing varies (give SET='KEY=VALUE ...', MODEL=FILE or GROUPS_FILE=FILE)))
$(call check_choice,STUDY,all groups sweep)
endif
# The tables the comparison reads, of a study whose tables are in $(1) ('-' for one STUDY does not make).
variant_tables = $(foreach t,groups.tsv groups-stats.txt sweep-grid.txt sweep-stats.txt sweep.tsv,$(if \
  $(or $(filter all,$(STUDY)),$(filter $(STUDY),$(firstword $(subst ., ,$(subst -, ,$(t)))))),$(1)/$(t),-))
# Each sub-make prints its running count (mk/progress.mk), unless V=1 or make -s.
variant_make = $(MAKE) --no-print-directory $(if $(or $(V),$(findstring s,$(make_flags))),,PROGRESS_SUB=1)
# (Checked on standard output first, so that a refused SET makes no folder.)
variant_model = $(fn-report) model-config $(if $(filter-out data/model.txt,$(MODEL)),--base $(MODEL)) $(if $(SET),--set $(SET))
variant: $(TOOLS) $(MODEL) $(GROUPS_FILE)
	@$(variant_model) --output - >/dev/null
	@mkdir -p $(VDIR)
	@$(variant_model) --output $(VDIR)/model.txt
	@echo "make variant: $(VDIR)/model.txt: $$(grep -c '# .*changed (the table' $(VDIR)/model.txt) parameter(s) changed; the variant's $(STUDY) into $(VDIR)"
	@+$(variant_make) MODEL=$(VDIR)/model.txt GROUPS_FILE=$(GROUPS_FILE) OUT=$(VDIR)/out FIG=$(VDIR)/figures $(STUDY)
	@echo "make variant: this study's $(STUDY), into $(OUT) (made where missing)"
	@+$(variant_make) MODEL=data/model.txt GROUPS_FILE=data/groups.txt $(STUDY)
	@$(fn-report) variant $(call variant_tables,$(TAB)) $(call variant_tables,$(VDIR)/out/tables) --groups data/groups.txt --variant-groups $(GROUPS_FILE) \
	  --names "this study,variant $(VARIANT)" --output $(VDIR)/changes.md
	@grep -E '^(This study|Variant|No verdict|[0-9]+ verdicts? differ)' $(VDIR)/changes.md
	@echo "make variant: the comparison in $(VDIR)/changes.md; the variant's tables in $(VDIR)/out/tables, its figures in $(VDIR)/figures"

# $(eval $(call control_blocks,NAME,CHANGES,ROWS)): a control's blocks from its variant's
# CHANGES (changes.md): NAME, the whole comparison, and NAME-brief for the README, the count of
# the verdicts that differ and the groups' rows of the variables ROWS (an alternation, as grep -E
# reads it: Poisson's ratio|σ11 tot \[Pa\]).
define control_blocks
$$(TAB)/$(1).md: $(2)
	@mkdir -p $$(@D)
	cp $$< $$@.tmp && mv $$@.tmp $$@
$$(TAB)/$(1)-brief.md: $(2)
	@mkdir -p $$(@D)
	{ grep -E '^([0-9]+ verdicts? differs?|No verdict)' $$<; echo; grep -E '^\| group \| variable \||^\|---' $$< | tail -n 2; \
	  grep -E "^\| [A-Za-z]+ \| ($(3)) \|" $$<; } >$$@.tmp && mv $$@.tmp $$@
README_BLOCKS += $(1):$(2) $(1)-brief:$(2)
endef
