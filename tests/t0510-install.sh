#!/bin/sh
# make install / make uninstall: into a temporary PREFIX, the tools, man pages (man1,
# man3, man5), libshcap.a, the public headers under include/shcap, shcap.pc, the gnuplot
# scripts and the Python reader (share/shcap/python/shcap_files.py, executable) land
# where they should; the installed tools run; man(1) finds the pages; a
# small C program built with `pkg-config --cflags --libs --static shcap` (warnings are
# errors) transforms a field and back to 1e-13 and writes an shcap file; shcap.pc
# requires the HDF5 flavour of the build (hdf5-serial where it exists) and its flags hold
# every library of every dependency (in any order, -L flags between them); DESTDIR stages
# the same layout while shcap.pc names the real PREFIX; `make uninstall` leaves no file.
# Only installs what is already built: the tree must be up to date (`make all`), so
# that the test never builds beside a concurrent build. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0510
# a make run from prove under `make check` must not join the parent's job server
unset MAKEFLAGS MAKELEVEL MFLAGS
MAKE=${MAKE_CMD:-make}

# make check builds first: a tree still out of date is a failure (a Makefile that
# always rebuilds something, or prove run before make all), not a skip
if ! $MAKE -s -q -C "$top" all >/dev/null 2>&1; then
	nok "the tree is built and up to date (make -q all): this test installs, it does not build"
	echo "1..$n"
	exit 1
fi
if ! command -v pkg-config >/dev/null 2>&1; then
	echo "1..0 # SKIP pkg-config not installed"
	exit 0
fi
version=$(sed -n 's/^VERSION *= *//p' "$top/config.mk")
P=$T/prefix

check "make install PREFIX=$P" $MAKE -s -C "$top" install PREFIX="$P"

# every file of the tree, in its place
missing=""
for f in "$top"/cmd/shcap-*.c; do
	t=$(basename "$f" .c)
	[ -x "$P/bin/$t" ] || missing="$missing bin/$t"
done
for f in "$top"/lib/*.h; do
	case $f in *-internal.h) continue ;; esac # not public: shared inside lib only
	[ -f "$P/include/shcap/${f##*/}" ] || missing="$missing include/shcap/${f##*/}"
done
[ -e "$P/include/shcap/h5io-internal.h" ] && missing="$missing (h5io-internal.h installed)"
for f in "$top"/man/man1/*.1 "$top"/man/man3/*.3 "$top"/man/man5/*.5; do
	s=${f%/*}
	[ -f "$P/share/man/${s##*/}/${f##*/}" ] || missing="$missing share/man/${s##*/}/${f##*/}"
done
for f in "$top"/share/gnuplot/*.gp; do
	[ -f "$P/share/shcap/gnuplot/${f##*/}" ] || missing="$missing share/shcap/gnuplot/${f##*/}"
done
for f in "$top"/share/python/*.py; do
	[ -x "$P/share/shcap/python/${f##*/}" ] || missing="$missing share/shcap/python/${f##*/}"
done
for f in lib/libshcap.a lib/pkgconfig/shcap.pc; do
	[ -f "$P/$f" ] || missing="$missing $f"
done
if [ -z "$missing" ]; then
	ok "tools, headers, man1, man3 and man5 pages, gnuplot scripts, the Python reader, libshcap.a, shcap.pc installed"
else nok "tools, headers, man1, man3 and man5 pages, gnuplot scripts, the Python reader, libshcap.a, shcap.pc installed" \
	"missing:$missing"; fi
if cmp -s "$top/lib/sht.h" "$P/include/shcap/sht.h" &&
   cmp -s "$top/man/man5/shcap.5" "$P/share/man/man5/shcap.5" &&
   cmp -s "$top/share/python/shcap_files.py" "$P/share/shcap/python/shcap_files.py"; then
	ok "installed files are copies of the tree's"
else nok "installed files are copies of the tree's"; fi
if "$P/bin/shcap-mesh" -V | grep -q "^shcap-mesh (shcap) $version\$"; then
	ok "the installed shcap-mesh runs and says version $version"
else nok "the installed shcap-mesh runs and says version $version"; fi
if "$P/bin/shcap-mesh" -q -p 4 | "$P/bin/shcap-moments" -q --tsv - | grep -q '^0	1	4.18879'; then
	ok "the installed tools form a pipeline (mesh | moments: V = 4 pi/3)"
else nok "the installed tools form a pipeline"; fi
# the installed reader runs from where it is (where python3-h5py is installed)
if command -v python3 >/dev/null 2>&1 && python3 -c 'import h5py, numpy' 2>/dev/null; then
	if "$P/share/shcap/python/shcap_files.py" --help | grep -q 'show'; then
		ok "the installed share/shcap/python/shcap_files.py runs (--help)"
	else nok "the installed share/shcap/python/shcap_files.py runs (--help)"; fi
else
	skip "python3 with h5py and numpy not installed: the installed reader not run"
fi
if command -v man >/dev/null 2>&1; then
	if man -M "$P/share/man" -w shcap-export 2>/dev/null | grep -q "$P/share/man/man1/shcap-export.1" &&
	   man -M "$P/share/man" -w 5 shcap 2>/dev/null | grep -q "$P/share/man/man5/shcap.5"; then
		ok "man -M PREFIX/share/man finds shcap-export(1) and shcap(5)"
	else nok "man -M PREFIX/share/man finds shcap-export(1) and shcap(5)"; fi
else
	skip "man not installed"
fi

# pkg-config: the installed shcap.pc first, then the caller's own directories (which
# t0520 uses to stand a crafted HDF5 .pc in for the system's)
export PKG_CONFIG_PATH="$P/lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
if [ "$(pkg-config --modversion shcap 2>&1)" = "$version" ] &&
   [ "$(pkg-config --variable=prefix shcap)" = "$P" ] &&
   [ "$(pkg-config --variable=datadir shcap)" = "$P/share/shcap" ]; then
	ok "pkg-config shcap: version $version, prefix and datadir the install's"
else nok "pkg-config shcap: version $version, prefix and datadir the install's" \
	"$(pkg-config --modversion shcap 2>&1) $(pkg-config --variable=prefix shcap 2>&1)"; fi
libs=$(pkg-config --libs --static shcap 2>&1)
cflags=$(pkg-config --cflags shcap 2>&1)
case " $libs " in
*" -lshcap "*"-lhdf5_hl "*"-fopenmp "*" -lhdf5 "*) ok "--libs --static: -lshcap, then -lhdf5_hl, -fopenmp, and -lhdf5 after them" ;;
*) nok "--libs --static: -lshcap, then -lhdf5_hl, -fopenmp, and -lhdf5 after them" "$libs" ;;
esac
# HDF5 is the serial flavour where Debian installs it by name (config.mk)
hdf5pc=hdf5
pkg-config --exists hdf5-serial && hdf5pc=hdf5-serial
requires=$(sed -n 's/^Requires.private: *//p' "$P/lib/pkgconfig/shcap.pc")
if [ "$requires" = "fftw3 gsl $hdf5pc" ]; then
	ok "shcap.pc: Requires.private: fftw3 gsl $hdf5pc (the flavour of the build)"
else nok "shcap.pc: Requires.private: fftw3 gsl $hdf5pc (the flavour of the build)" \
	"Requires.private: $requires"; fi
# each library of each dependency is in the flags, word by word: a .pc may give -L
# between them (hdf5-openmpi: -lhdf5 -L/usr/lib/x86_64-linux-gnu/openmpi/lib -lmpi)
for dep in fftw3 gsl $hdf5pc; do
	lost=""
	for l in $(pkg-config --libs-only-l --static "$dep"); do
		case " $libs " in *" $l "*) ;; *) lost="$lost $l" ;; esac
	done
	if [ -z "$lost" ]; then ok "--libs --static has $dep's libraries"
	else nok "--libs --static has $dep's libraries" "missing:$lost" "$libs"; fi
done

cat > prog.c <<'EOF'
/* A program of a user of the installed library: a transform and back, and a file. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <shcap/h5io.h>
#include <shcap/mesh.h>
#include <shcap/sht.h>
#include <shcap/status.h>

int main(int argc, char **argv)
{
	const int p = 8;
	shcap_sht *sht = shcap_sht_alloc(p);
	size_t nc = shcap_sht_ncoef(p), np, i;
	double *c, *back, *grid, err = 0;
	struct shcap_mesh_spec spec;
	shcap_mesh *m;
	shcap_h5 *f;

	if (!sht || argc != 2) {
		fprintf(stderr, "prog: %s\n", shcap_errmsg());
		return 1;
	}
	np = shcap_sht_npoints(sht);
	c = calloc(nc, sizeof *c);
	back = calloc(nc, sizeof *back);
	grid = calloc(np, sizeof *grid);
	for (i = 0; i < nc; i++)
		c[i] = 1.0 / (1.0 + i);
	shcap_sht_synthesise(sht, c, grid);
	shcap_sht_analyse(sht, grid, back);
	for (i = 0; i < nc; i++)
		err = fmax(err, fabs(back[i] - c[i]));
	printf("degree %d, %zu points, round trip error %.3g\n", shcap_sht_degree(sht), np, err);
	shcap_mesh_spec_default(&spec);
	spec.p = 4;
	if (shcap_mesh_build(&spec, &m) || shcap_h5_create(argv[1], &f) ||
	    shcap_mesh_write(m, f) || shcap_h5_commit(f)) {
		fprintf(stderr, "prog: %s\n", shcap_errmsg());
		return 1;
	}
	shcap_mesh_free(m);
	shcap_sht_free(sht);
	free(c), free(back), free(grid);
	return err < 1e-13 ? 0 : 1;
}
EOF
CC=${CC:-cc}
# shellcheck disable=SC2086
check "cc -std=c11 -Wall -Wextra -Werror \$(pkg-config --cflags --libs --static shcap) builds prog" \
	$CC -std=c11 -Wall -Wextra -Werror $cflags -o prog prog.c $libs
if ./prog m.h5 > prog.out 2>&1 && grep -q '^degree 8, 162 points, round trip error' prog.out; then
	ok "prog: shcap_sht_alloc(8), synthesise and analyse back to 1e-13 ($(sed 's/.*error //' prog.out))"
else nok "prog: shcap_sht_alloc(8), synthesise and analyse back to 1e-13" "$(cat prog.out)"; fi
if h5ls m.h5/mesh/position 2>/dev/null | grep -q '{3, 25}'; then
	ok "prog wrote an shcap file through lib/h5io (HDF5 and its high-level library linked)"
else nok "prog wrote an shcap file through lib/h5io"; fi

check "make uninstall PREFIX=$P" $MAKE -s -C "$top" uninstall PREFIX="$P"
left=$(find "$P" ! -type d)
if [ -z "$left" ]; then ok "after make uninstall no file is left under the prefix"
else nok "after make uninstall no file is left under the prefix" "$left"; fi

# DESTDIR: staged under it, but shcap.pc names the real prefix
D=$T/stage
check "make install DESTDIR=$D PREFIX=/opt/shcap" \
	$MAKE -s -C "$top" install DESTDIR="$D" PREFIX=/opt/shcap
if [ -x "$D/opt/shcap/bin/shcap-export" ] && [ -f "$D/opt/shcap/lib/libshcap.a" ] &&
   [ -f "$D/opt/shcap/share/man/man5/shcap.5" ] && [ ! -e /opt/shcap/lib/pkgconfig/shcap.pc ] &&
   grep -q '^prefix=/opt/shcap$' "$D/opt/shcap/lib/pkgconfig/shcap.pc" &&
   ! grep -q "$D" "$D/opt/shcap/lib/pkgconfig/shcap.pc"; then
	ok "DESTDIR: files staged under DESTDIR/opt/shcap, shcap.pc says prefix=/opt/shcap"
else nok "DESTDIR: files staged under DESTDIR/opt/shcap, shcap.pc says prefix=/opt/shcap" \
	"$(find "$D" | head -20)"; fi
check "make uninstall DESTDIR=$D PREFIX=/opt/shcap" \
	$MAKE -s -C "$top" uninstall DESTDIR="$D" PREFIX=/opt/shcap
left=$(find "$D" ! -type d)
if [ -z "$left" ]; then ok "DESTDIR: after make uninstall no file is left"
else nok "DESTDIR: after make uninstall no file is left" "$left"; fi
if [ -z "$(find "$top" -name shcap.pc)" ]; then ok "install wrote no shcap.pc into the tree"
else nok "install wrote no shcap.pc into the tree" "$(find "$top" -name shcap.pc)"; fi

echo "1..$n"
