#!/bin/sh
# The build does not depend on which HDF5 flavour pkg-config finds as "hdf5". Against
# crafted .pc files: (1) as installed, `make print-flags` names hdf5-serial where that
# .pc exists (Debian), else hdf5, and its flags are that flavour's; (2) with an MPI
# hdf5.pc beside the serial one (what Debian's hdf5.pc becomes once libhdf5-mpi-dev is
# installed: other include directory, -L then -lmpi after -lhdf5), the flags are still
# the serial ones, with nothing of the MPI .pc, the installed shcap.pc's too, and t0510
# (install, a program built against shcap.pc) passes; (3) with hdf5.pc alone the build falls back to it; (4) with
# a flavour whose libraries are not contiguous (-lhdf5 -L... -lm), t0510 still passes.
# In (1)-(3) a probe program built with the printed flags includes serial headers
# (no H5_HAVE_PARALLEL), calls libhdf5 and its high-level library, runs, and links no
# MPI library. Nothing is installed on the machine: the .pc files live in the scratch
# directory (PKG_CONFIG_PATH, PKG_CONFIG_LIBDIR). TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0520
# a make run from prove under `make check` must not join the parent's job server
unset MAKEFLAGS MAKELEVEL MFLAGS
MAKE=${MAKE_CMD:-make}
CC=${CC:-cc}

if ! command -v pkg-config >/dev/null 2>&1; then
	echo "1..0 # SKIP pkg-config not installed"
	exit 0
fi
unset PKG_CONFIG_PATH PKG_CONFIG_LIBDIR
if pkg-config --exists hdf5-serial; then serial=hdf5-serial
elif pkg-config --exists hdf5; then serial=hdf5
else
	echo "1..0 # SKIP no HDF5 .pc file (make deps)"
	exit 0
fi
serial_pc=$(pkg-config --variable=pcfiledir $serial)/$serial.pc

# flag NAME: the value of NAME in print-flags (in flags.txt)
flag() { sed -n "s/^$1 = //p" flags.txt; }
# print_flags DESCRIPTION: one test: make print-flags succeeds (output in flags.txt)
print_flags() {
	if $MAKE -s -C "$top" print-flags >flags.txt 2>flags.err && [ -n "$(flag HDF5_PC)" ]; then
		ok "$1: make print-flags names the flavour: $(flag HDF5_PC)"
	else nok "$1: make print-flags names the flavour" "$(cat flags.txt flags.err)"; fi
}
# has_words WORDS: every word of WORDS is a word of CPPFLAGS or LDLIBS (says which not)
has_words() {
	_all=" $(flag CPPFLAGS) $(flag LDLIBS) " _lost=""
	for _w in $1; do
		case $_all in *" $_w "*) ;; *) _lost="$_lost $_w" ;; esac
	done
	echo "missing:$_lost" >log
	[ -z "$_lost" ]
}

cat > probe.c <<'EOF'
/* Built with the flags of make print-flags: serial HDF5 and its high-level library. */
#include <stdio.h>

#include <hdf5.h>
#include <hdf5_hl.h>

#ifdef H5_HAVE_PARALLEL
#error "these are the headers of a parallel (MPI) HDF5"
#endif

int main(void)
{
	static const unsigned char junk[64];
	unsigned maj, min, rel;

	H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
	if (H5get_libversion(&maj, &min, &rel) < 0)
		return 1;
	/* the high-level library refuses an image that is not HDF5 */
	if (H5LTopen_file_image((void *)junk, sizeof junk, 0) >= 0)
		return 1;
	printf("HDF5 %u.%u.%u\n", maj, min, rel);
	return 0;
}
EOF
# probe DESCRIPTION: one test: probe.c builds with the printed flags, runs, links no MPI
probe() {
	rm -f probe
	# shellcheck disable=SC2046 # the flags are words
	if $CC $(flag CPPFLAGS) $(flag CFLAGS) -o probe probe.c $(flag LDFLAGS) $(flag LDLIBS) \
		>probe.out 2>&1 && ./probe >>probe.out 2>&1; then
		if command -v ldd >/dev/null 2>&1 && ldd ./probe | grep -qi 'mpi'; then
			nok "$1: the probe links an MPI library" "$(ldd ./probe | grep -i mpi)"
		else ok "$1: a probe with serial headers, libhdf5 and libhdf5_hl builds and runs ($(tail -n 1 probe.out))"; fi
	else nok "$1: a probe with serial headers, libhdf5 and libhdf5_hl builds and runs" \
		"$(head -c 900 probe.out)"; fi
}
# nested_t0510 DESCRIPTION: one test: tests/t0510-install.sh passes in this environment
nested_t0510() {
	sh "$top/tests/t0510-install.sh" >t0510.out 2>&1
	_rc=$?
	if grep -q '^1\.\.0 # SKIP' t0510.out; then skip "$1: t0510 skipped ($(sed -n 's/^1..0 # SKIP //p' t0510.out))"
	elif [ $_rc -eq 0 ] && grep -q '^1\.\.[1-9]' t0510.out && ! grep -q '^not ok' t0510.out; then
		ok "$1: t0510-install passes ($(grep -c '^ok' t0510.out) tests)"
	else nok "$1: t0510-install passes" "exit $_rc" "$(grep -A3 '^not ok' t0510.out | head -c 900)"; fi
}

# (1) as installed
print_flags "as installed"
test "$(flag HDF5_PC)" = $serial
report $? "as installed: the flavour is $serial (hdf5-serial whenever that .pc exists)"
has_words "$(pkg-config --cflags --libs $serial)"
report $? "as installed: the flags hold $serial's Cflags and Libs"
case " $(flag LDLIBS) " in *" -lhdf5_hl "*" -lhdf5 "*) ok "as installed: -lhdf5_hl before -lhdf5" ;;
*) nok "as installed: -lhdf5_hl before -lhdf5" "$(flag LDLIBS)" ;; esac
probe "as installed"

# (2) an MPI hdf5.pc found first, beside the serial flavour
mkdir mpi
cat > mpi/hdf5.pc <<'EOF'
prefix=/nonexistent/t0520/hdf5/openmpi
Name: HDF5
Description: crafted by t0520: an MPI build, as Debian's hdf5.pc is beside libhdf5-mpi-dev
Version: 1.10.8
Cflags: -I${prefix}/include
Libs: -L${prefix} -lhdf5 -L/nonexistent/t0520/openmpi/lib -lmpi
EOF
if [ $serial != hdf5-serial ]; then
	skip "MPI hdf5.pc beside hdf5-serial: no hdf5-serial.pc here (not Debian's layout)"
	skip "MPI hdf5.pc beside hdf5-serial: flags"
	skip "MPI hdf5.pc beside hdf5-serial: probe"
	skip "MPI hdf5.pc beside hdf5-serial: shcap.pc"
	skip "MPI hdf5.pc beside hdf5-serial: t0510"
else
	export PKG_CONFIG_PATH="$T/mpi"
	if pkg-config --libs hdf5 | grep -q -- '-lmpi'; then
		print_flags "MPI hdf5.pc first"
		all="$(flag CPPFLAGS) $(flag LDLIBS)"
		test "$(flag HDF5_PC)" = hdf5-serial && has_words "$(pkg-config --cflags --libs hdf5-serial)" &&
			case $all in *nonexistent*|*-lmpi*) false ;; esac
		report $? "MPI hdf5.pc first: hdf5-serial's flags, nothing of the MPI .pc ($(flag LDLIBS))"
		probe "MPI hdf5.pc first"
		# the installed shcap.pc asks for the serial flavour too
		# (installs only a built tree, as t0510: never a build beside a concurrent one)
		if ! $MAKE -s -q -C "$top" all >/dev/null 2>&1; then
			skip "MPI hdf5.pc first: installed shcap.pc: the tree is not built (make all)"
		elif $MAKE -s -C "$top" install PREFIX="$T/prefix" >install.out 2>&1; then
			pc=$(PKG_CONFIG_PATH="$T/prefix/lib/pkgconfig:$T/mpi" \
				pkg-config --cflags --libs --static shcap 2>&1)
			case $pc in
			*nonexistent*|*-lmpi*|"") nok "MPI hdf5.pc first: installed shcap.pc's flags are serial" "$pc" ;;
			*) ok "MPI hdf5.pc first: installed shcap.pc's flags are serial" ;;
			esac
		else nok "MPI hdf5.pc first: make install" "$(cat install.out)"; fi
		nested_t0510 "MPI hdf5.pc first"
	else
		nok "the crafted MPI hdf5.pc is what pkg-config finds as hdf5" "$(pkg-config --libs hdf5 2>&1)"
	fi
	unset PKG_CONFIG_PATH
fi

# (3) hdf5.pc alone: every .pc of the system but the HDF5 ones, and hdf5.pc = the
# serial flavour's with a marker
mkdir plain
for d in $(pkg-config --variable pc_path pkg-config | tr ':' ' '); do
	for f in "$d"/*.pc; do
		[ -f "$f" ] || continue
		case ${f##*/} in hdf5*.pc) continue ;; esac
		[ -e "plain/${f##*/}" ] || ln -s "$f" "plain/${f##*/}"
	done
done
sed 's/^Cflags:\(.*\)$/Cflags:\1 -DSHCAP_T0520_PLAIN/' "$serial_pc" > plain/hdf5.pc
export PKG_CONFIG_LIBDIR="$T/plain"
if ! pkg-config --exists hdf5-serial && pkg-config --cflags hdf5 | grep -q SHCAP_T0520_PLAIN; then
	print_flags "hdf5.pc alone"
	test "$(flag HDF5_PC)" = hdf5 && has_words "-DSHCAP_T0520_PLAIN $(pkg-config --libs hdf5)"
	report $? "hdf5.pc alone: the build falls back to hdf5 and its flags"
	probe "hdf5.pc alone"
else
	nok "the crafted directory holds hdf5.pc and no hdf5-serial.pc" "$(pkg-config --cflags hdf5 2>&1)"
fi
unset PKG_CONFIG_LIBDIR

# (4) the flavour's libraries not contiguous: -L between them, as with hdf5-openmpi
mkdir -p nc/lib
for pc in hdf5 $serial; do
	sed "s|^Libs:\(.*\)$|Libs:\1 -L$T/nc/lib -lm|" "$serial_pc" > "nc/$pc.pc"
done
export PKG_CONFIG_PATH="$T/nc"
case " $(pkg-config --libs $serial) " in
*" -lhdf5 -L$T/nc/lib -lm "*) nested_t0510 "$serial's libraries -lhdf5 -L... -lm" ;;
*) nok "the crafted $serial.pc gives -lhdf5 -L... -lm" "$(pkg-config --libs $serial 2>&1)" ;;
esac
unset PKG_CONFIG_PATH

echo "1..$n"
