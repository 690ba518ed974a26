# Plain GNU make build of legacy_sph, for users without CMake. From this folder:
#
#   make                      the four programs, in build/bin/
#   make shock_tube_direct    one of them
#   make BUILD=/tmp/sph FC=gfortran FFLAGS="-O2 -ffp-contract=off -Wall"   elsewhere, other flags
#   make clean
#   make bgrid                the two scenes with bgrid's drop-in (needs bgrid installed, found
#                             with pkg-config: PKG_CONFIG_PATH=<prefix>/lib/pkgconfig make bgrid)
#
# Each program is the sources listed in sources.txt compiled against one scene's param.inc
# (scenes/<scene>/), with the PARAMETER nnps set by sed, in its own folder build/<program>/. A
# program is declared by
#
#   $(eval $(call sph_program,<name>,<scene>,<nnps>,<sources>,<libraries>))
#
# so a variant that swaps files only passes another source list, for example
#   $(filter-out src/direct_find.f src/link_list.f,$(SPH_SOURCES)) my/direct_find.f my/link_list.f

# GNU make's built-in FC is f77; take gfortran unless FC is set.
ifeq ($(origin FC),default)
FC := gfortran
endif
FFLAGS ?= -O2 -ffp-contract=off -Wall -Wno-unused-dummy-argument
BUILD ?= build

# The sources, from the list that CMakeLists.txt reads too (comment lines start with '#'): the
# book's routines in src/, our harness in harness/.
SPH_SOURCES := $(shell grep '^[a-z]' sources.txt)
SPH_INCLUDES := $(wildcard src/*.inc harness/*.inc)

PROGRAMS := shock_tube_direct shear_cavity_direct shock_tube_linklist shear_cavity_linklist

.PHONY: all clean $(PROGRAMS)
all: $(PROGRAMS)

# sph_object(<name>,<source>): compile one source for program <name>.
define sph_object
$(BUILD)/$(1)/$(basename $(notdir $(2))).o: $(2) $(BUILD)/$(1)/param.inc $(SPH_INCLUDES)
	$$(FC) $$(FFLAGS) $$(EXTRA_FFLAGS_$(1)) -I$(BUILD)/$(1) -Isrc -Iharness -c $(2) -o $$@
endef

# sph_program(<name>,<scene>,<nnps>,<sources>,<libraries>): the program build/bin/<name>.
define sph_program
$(1): $(BUILD)/bin/$(1)
$(BUILD)/$(1)/param.inc: scenes/$(2)/param.inc
	@mkdir -p $$(@D)
	sed -e 's/parameter (nnps = [0-9]*)/parameter (nnps = $(3))/' $$< > $$@
$(BUILD)/bin/$(1): $(foreach s,$(4),$(BUILD)/$(1)/$(basename $(notdir $(s))).o)
	@mkdir -p $$(@D)
	$$(FC) $$(FFLAGS) -o $$@ $$^ $(5)
$(foreach s,$(4),$(eval $(call sph_object,$(1),$(s))))
endef

$(eval $(call sph_program,shock_tube_direct,shock_tube,1,$(SPH_SOURCES),))
$(eval $(call sph_program,shear_cavity_direct,shear_cavity,1,$(SPH_SOURCES),))
$(eval $(call sph_program,shock_tube_linklist,shock_tube,2,$(SPH_SOURCES),))
$(eval $(call sph_program,shear_cavity_linklist,shear_cavity,2,$(SPH_SOURCES),))

# The same programs with bgrid's drop-in in place of direct_find.f and link_list.f, the way a user
# swaps the files in an old makefile: the drop-in's folder, its include flags and its libraries
# all come from pkg-config.
BGRID_PROGRAMS := shock_tube_bgrid shear_cavity_bgrid
.PHONY: bgrid $(BGRID_PROGRAMS)
ifeq ($(shell pkg-config --exists bgrid 2>/dev/null && echo yes),yes)
BGRID_DROPIN := $(shell pkg-config --variable=dropindir bgrid)
BGRID_SOURCES := $(filter-out src/direct_find.f src/link_list.f,$(SPH_SOURCES)) \
  $(addprefix $(BGRID_DROPIN)/,direct_find.f link_list.f bgrid_dropin.f)
BGRID_LIBS := $(shell pkg-config --libs bgrid)
bgrid: $(BGRID_PROGRAMS)
EXTRA_FFLAGS_shock_tube_bgrid := $(shell pkg-config --cflags bgrid)
EXTRA_FFLAGS_shear_cavity_bgrid := $(shell pkg-config --cflags bgrid)
$(eval $(call sph_program,shock_tube_bgrid,shock_tube,1,$(BGRID_SOURCES),$(BGRID_LIBS)))
$(eval $(call sph_program,shear_cavity_bgrid,shear_cavity,1,$(BGRID_SOURCES),$(BGRID_LIBS)))
else
bgrid $(BGRID_PROGRAMS):
	@echo "bgrid is not installed where pkg-config looks (set PKG_CONFIG_PATH=<prefix>/lib/pkgconfig)"
	@exit 1
endif

clean:
	rm -rf $(BUILD)
