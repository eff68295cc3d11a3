# Makefile of a model exported by `needlegen export c` (plain make; CMakeLists.txt builds the same).
#
#   make              checks the sources against SHA256SUMS, then builds libneedlegen_model.a,
#                     libneedlegen_model.so and ./example
#   make run          runs ./example (the exported case's CSV on standard output)
#   make clean
#
# CFLAGS may be set (make CFLAGS="-O3 -march=native"); model_aux.c (functions the step does not
# call) is built at -O0 as needlegen builds it, the rest at $(OPT).
CC ?= cc
LD ?= ld
OPT ?= -O2
CFLAGS ?=
SHA256 := $(shell command -v sha256sum 2>/dev/null || (command -v shasum >/dev/null 2>&1 && echo "shasum -a 256"))
LIBOBJ := model.o model_aux.o needlegen_model.o needlegen_linalg.o
SOURCES := $(shell cut -c 67- SHA256SUMS 2>/dev/null)
# symbols of the generated functions stay inside the library (only the ng_ interface is exported);
# on Linux the library's own calls bind to its own definitions (another model's library loaded
# beside it cannot take them over)
LIBFLAGS := -fPIC -fvisibility=hidden
comma := ,
SOFLAGS := $(if $(filter Linux,$(shell uname -s)),-Wl$(comma)-Bsymbolic)

all: libneedlegen_model.a libneedlegen_model.so example

# a build from edited or missing sources is refused (as needlegen's Python runtime refuses them)
.verified: SHA256SUMS $(wildcard $(SOURCES))
	@if [ -z "$(SHA256)" ]; then echo "needlegen export: neither sha256sum nor shasum is installed to check the sources with: install coreutils" >&2; exit 1; fi
	@bad=$$($(SHA256) -c SHA256SUMS 2>/dev/null | grep -v ': OK$$' | tr '\n' ' '); \
	if [ -n "$$bad" ]; then echo "needlegen export: the sources differ from SHA256SUMS ($$bad): edited or missing after the export; export the model again with needlegen export c" >&2; exit 1; fi
	@touch $@

model.o: $(wildcard model.c) .verified
	$(CC) $(OPT) $(CFLAGS) $(LIBFLAGS) -c model.c -o $@
model_aux.o: $(wildcard model_aux.c) .verified
	$(CC) -O0 $(CFLAGS) $(LIBFLAGS) -c model_aux.c -o $@
needlegen_model.o: $(wildcard needlegen_model.c) needlegen_model.h model_info.h needlegen_linalg.h .verified
	$(CC) $(OPT) $(CFLAGS) $(LIBFLAGS) -c needlegen_model.c -o $@
needlegen_linalg.o: $(wildcard needlegen_linalg.c) needlegen_linalg.h .verified
	$(CC) $(OPT) $(CFLAGS) $(LIBFLAGS) -c needlegen_linalg.c -o $@
case.o: $(wildcard case.c) case_info.h .verified
	$(CC) $(OPT) $(CFLAGS) -c case.c -o $@
example.o: $(wildcard example.c) needlegen_model.h case_info.h .verified
	$(CC) $(OPT) $(CFLAGS) -c example.c -o $@

# the static library: one object whose hidden symbols (the generated functions: step, init, ...)
# are made local where binutils are at hand, so that they cannot clash with a host's own names
libneedlegen_model.a: $(LIBOBJ)
	rm -f $@ needlegen_model_all.o
	@if command -v objcopy >/dev/null 2>&1 && $(LD) -r -o needlegen_model_all.o $(LIBOBJ) 2>/dev/null && \
	    objcopy --localize-hidden needlegen_model_all.o; then ar rcs $@ needlegen_model_all.o; \
	else echo "needlegen export: no ld -r / objcopy: the archive keeps the generated functions' global names"; \
	     ar rcs $@ $(LIBOBJ); fi
libneedlegen_model.so: $(LIBOBJ)
	$(CC) -shared $(CFLAGS) $(SOFLAGS) $(LIBOBJ) -o $@ -lm
example: example.o case.o libneedlegen_model.a
	$(CC) $(CFLAGS) example.o case.o libneedlegen_model.a -o $@ -lm

run: example
	./example

clean:
	rm -f *.o libneedlegen_model.a libneedlegen_model.so example .verified

.PHONY: all run clean
