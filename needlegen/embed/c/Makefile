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
OPT ?= -O2
CFLAGS ?=
SHA256 := $(shell command -v sha256sum 2>/dev/null || echo "shasum -a 256")
LIBOBJ := model.o model_aux.o needlegen_model.o
# symbols of the generated functions stay inside the library (only the ng_ interface is exported)
LIBFLAGS := -fPIC -fvisibility=hidden

all: libneedlegen_model.a libneedlegen_model.so example

# a build from edited sources is refused (as needlegen's Python runtime refuses them)
.verified: SHA256SUMS $(shell cut -c 67- SHA256SUMS)
	@$(SHA256) -c SHA256SUMS >/dev/null 2>&1 || { echo "needlegen export: the sources differ from SHA256SUMS (edited after the export): export the model again with needlegen export c" >&2; exit 1; }
	@touch $@

model.o: model.c .verified
	$(CC) $(OPT) $(CFLAGS) $(LIBFLAGS) -c model.c -o $@
model_aux.o: model_aux.c .verified
	$(CC) -O0 $(CFLAGS) $(LIBFLAGS) -c model_aux.c -o $@
needlegen_model.o: needlegen_model.c needlegen_model.h model_info.h .verified
	$(CC) $(OPT) $(CFLAGS) $(LIBFLAGS) -c needlegen_model.c -o $@
case.o: case.c case_info.h .verified
	$(CC) $(OPT) $(CFLAGS) -c case.c -o $@
example.o: example.c needlegen_model.h case_info.h .verified
	$(CC) $(OPT) $(CFLAGS) -c example.c -o $@

libneedlegen_model.a: $(LIBOBJ)
	rm -f $@ && ar rcs $@ $(LIBOBJ)
libneedlegen_model.so: $(LIBOBJ)
	$(CC) -shared $(CFLAGS) $(LIBOBJ) -o $@ -lm
example: example.o case.o libneedlegen_model.a
	$(CC) $(CFLAGS) example.o case.o libneedlegen_model.a -o $@ -lm

run: example
	./example

clean:
	rm -f *.o libneedlegen_model.a libneedlegen_model.so example .verified

.PHONY: all run clean
