# ---- what make prints: a running count, as Ninja does, and a closing line ----------------------
# Each run of a tool is one line, "[k/N] TOOL TARGET", where N is what a dry run of the same goals
# (make -n) would run, counted once before anything is made; at each tenth of N the line adds
# the time so far and an estimate of what is left. A study's target (make all, groups, rve-size,
# ...) ends with a line of what was made, in how long, and where it is. V=1 prints make's own
# output instead: every command, as make runs it. So does a make that is not the user's own
# (one run by a recipe or a test, unless the recipe passes PROGRESS_SUB=1, as make variant does),
# and make -s prints neither.
#
# The count is kept in make's own memory: a recipe is expanded by the one make process just
# before it runs, -j or not, so that the tools' recipes need no shell for it (a solve is ~10 ms;
# make execs it directly when its recipe has no shell syntax).
# Goals that print their own progress, or nothing to count:
PROGRESS_QUIET_GOALS := help clean clean-figures deps tools test test-slurm verify verify-bytes reference fuzz fuzz-merge \
  readme figure-data print-% bench bench-% variant compression-control readings-control
make_flags := $(if $(filter -%,$(firstword $(MAKEFLAGS))),,$(firstword $(MAKEFLAGS)))
PROGRESS := $(if $(or $(V),$(if $(PROGRESS_SUB),,$(filter-out 0,$(MAKELEVEL))),$(findstring n,$(make_flags)),$(findstring s,$(make_flags)),$(findstring q,$(make_flags)),\
  $(filter $(PROGRESS_QUIET_GOALS),$(or $(MAKECMDGOALS),all)),$(PROGRESS_COUNT)),,on)
ifneq ($(PROGRESS_COUNT),)
# The dry run: one marker per tool run, nothing else counted (make -n prints its commands too).
step = $(info fibnet-step)
else ifneq ($(PROGRESS),)
ifneq ($(DATA_READ),)
.SILENT:
progress.t0 := $(shell date +%s.%N)
# The dry run takes the tools as they are (mk/build.mk): a build stamp newer than them, after an
# edit that did not change their bytes, is no reason to count every run that depends on them.
progress.n := $(shell $(MAKE) -n --no-print-directory $(MAKEOVERRIDES) PROGRESS_COUNT=1 $(MAKECMDGOALS) 2>/dev/null | grep -c '^fibnet-step$$')
progress.slots := $(shell seq 1 $(progress.n))
progress.tick := $(shell n=$(progress.n); t=$$(( n / 10 > 0 ? n / 10 : 1 )); seq $$t $$t $$n)
progress.k = $(words $(progress.done))
# "12 s, ~40 s left" from the time so far and the share of the count done.
progress.time = $(shell awk -v t0=$(progress.t0) -v t=$$(date +%s.%N) -v k=$(1) -v n=$(2) 'BEGIN { e = t - t0; f = e < 10 ? "%.1f s" : "%.0f s"; printf f, e; r = e * (n - k) / k; if (k < n) printf ", ~" (r < 10 ? "%.1f s" : "%.0f s") " left", r }')
# $(call step,TOOL): the line for one run of TOOL making $@ (expanded as the recipe starts).
step = $(eval progress.done += $(1))$(info [$(progress.k)/$(if $(word $(progress.k),$(progress.slots)),$(progress.n),$(progress.k))] $(1) $@$(if \
  $(filter $(progress.k),$(progress.tick)),  ($(call progress.time,$(progress.k),$(progress.n)))))
# $(progress_end): the closing line, from the last goal of the command line.
progress.runs = $(subst @, ,$(subst $(space),$(comma)$(space),$(foreach t,$(sort $(progress.done)),$(words $(filter $(t),$(progress.done)))@$(t))))
# (A command, not $(info): make expands a recipe's lines before it runs the first.) What it took
# is kept in $(OUT)/times/GOAL (seconds, runs, date), which make help shows.
progress_end = $(if $(filter $@,$(lastword $(or $(MAKECMDGOALS),all))),@echo "make $@: $(if $(progress.done),$(progress.k) runs \
  ($(progress.runs)) in $(call progress.time,1,1),nothing to do$(comma) everything up to date); results in $(OUT)/$(if \
  $(filter-out $(OUT)/%,$(FIG)/),$(comma) figures in $(FIG)/)"$(if $(progress.done), && mkdir -p $(OUT)/times && \
  awk -v t0=$(progress.t0) -v t=$$(date +%s.%N) -v k=$(progress.k) -v d=$$(date +%F) 'BEGIN { print t - t0 " " k " " d }' >$(OUT)/times/$@))
endif
endif
