# ---- the build: what the tools need (installed where missing), then the tools ---------------------
TOOL_NAMES := fn-generate fn-prestretch fn-solve fn-summarize fn-stats fn-report
TOOLS := $(addprefix $(BIN)/,$(TOOL_NAMES))
# fn-solve's plugins beside it: the CHOLMOD backend (loaded for large systems only), which every
# solve depends on, and BoomerAMG (loaded for --preconditioner amg only), which no study asks for.
PLUGIN := $(BIN)/libfibnet_cholmod.so $(BIN)/libfibnet_hypre.so
SOLVER := $(BIN)/fn-solve $(BIN)/libfibnet_cholmod.so
SOURCES := CMakeLists.txt cmake/build-record.cmake $(wildcard src/*.hpp src/*.cpp src/*/*.hpp src/*/*.cpp src/*/*/*.cpp)
.PHONY: tools deps

deps: $(BUILD)/deps.stamp
$(BUILD)/deps.stamp: pipeline/install-deps.sh
	@mkdir -p $(BUILD)
	pipeline/install-deps.sh
	@touch $@

# CMake builds the tools (not the tests: make test builds those) into $(BUILD)/stage; each is
# installed into $(BIN) only when its bytes change, so that a solution is remade only when the
# solver that made it changed (a comment edited in the library rebuilds it, and reruns nothing;
# make -n, which cannot run the tools' empty recipe, still lists the solves it would then find
# up to date).
tools: $(TOOLS) $(PLUGIN)
$(if $(filter-out $(wildcard $(TOOLS) $(PLUGIN)),$(TOOLS) $(PLUGIN)),$(shell rm -f $(BUILD)/tools.stamp))
# (In make's progress count, a dry run, the tools as they are: mk/progress.mk.)
$(TOOLS) $(PLUGIN): $(if $(PROGRESS_COUNT),,$(BUILD)/tools.stamp) ;
# A new build directory uses Ninja, which compiles the layers' and the tools' units in any order
# their headers allow (Make's generator builds one target after another); one made before keeps
# its generator.
GENERATOR = $(if $(wildcard $(BUILD)/CMakeCache.txt),,-G Ninja)
$(BUILD)/tools.stamp: $(SOURCES) tests/CMakeLists.txt $(BUILD)/deps.stamp
	cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=Release >/dev/null
	cmake --build $(BUILD) -j$(JOBS) $(addprefix --target ,$(TOOL_NAMES) fibnet_cholmod fibnet_hypre build_record)
	@mkdir -p $(BIN)
	@for t in $(TOOL_NAMES) $(notdir $(PLUGIN)); do cmp -s $(BUILD)/stage/$$t $(BIN)/$$t || { cp $(BUILD)/stage/$$t $(BIN)/$$t.tmp && mv $(BIN)/$$t.tmp $(BIN)/$$t && echo "installed $(BIN)/$$t"; }; done
	@cp $(BUILD)/stage/fibnet-build.txt $(BIN)/fibnet-build.txt.tmp && mv $(BIN)/fibnet-build.txt.tmp $(BIN)/fibnet-build.txt
	@touch $@
