# ---- make readme: the generated blocks of README.md and doc/*.md --------------------------------
# Each block "<!-- begin NAME -->" ... "<!-- end NAME -->" is the file $(TAB)/NAME.md. make all's
# tables always; each study's (README_BLOCKS, NAME:FILE) where FILE says the study ran here.
.PHONY: readme
block_name = $(word 1,$(subst :, ,$(1)))
block_input = $(word 2,$(subst :, ,$(1)))
STUDY_BLOCKS = $(foreach b,$(README_BLOCKS),$(if $(wildcard $(call block_input,$(b))),$(TAB)/$(call block_name,$(b)).md))
readme: $(TABLES) $(TAB)/example.md $$(STUDY_BLOCKS)
	pipeline/update-readme.sh $(TAB) README.md $(wildcard doc/*.md)

# The worked example (README, "By hand"): the tools on one network, each command as pasted and
# what it prints (tests/pipeline/example.sh runs the README's block itself in a clean shell).
$(TAB)/example.md: pipeline/example.sh $(TOOLS) data/model.txt data/groups.txt data/calibration.txt
	@mkdir -p $(@D)
	pipeline/example.sh $(OUT) $@
