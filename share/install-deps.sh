#!/bin/sh
# Install what shcap needs to build and test when pkg-config cannot find it.
# Debian/Ubuntu: through apt-get (as root, or with sudo). Elsewhere: name the packages.
set -eu
# `sh share/install-deps.sh gnuplot`: gnuplot, which the studies' figures need (study.mk
# asks before a study runs any case), installed the same way or named.
if [ "${1:-}" = gnuplot ]; then
  command -v gnuplot >/dev/null 2>&1 && exit 0
  if command -v apt-get >/dev/null 2>&1 &&
     { [ "$(id -u)" -eq 0 ] || command -v sudo >/dev/null 2>&1; }; then
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "shcap: installing gnuplot (the studies' figures) through apt-get: gnuplot-nox" >&2
    $sudo apt-get update -qq &&
      DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq gnuplot-nox >/dev/null &&
      command -v gnuplot >/dev/null 2>&1 && exit 0
    echo "shcap: apt-get could not install gnuplot-nox" >&2
    exit 1
  fi
  cat >&2 <<MSG
shcap: gnuplot not found, and no apt-get to install it: install gnuplot, e.g.
  Fedora:  dnf install gnuplot
  macOS:   brew install gnuplot
MSG
  exit 1
fi
missing=""
for pc in fftw3 gsl; do
  pkg-config --exists "$pc" 2>/dev/null || missing="$missing $pc"
done
# HDF5 as config.mk asks for it: the serial flavour by name (Debian), else hdf5
pkg-config --exists hdf5-serial 2>/dev/null || pkg-config --exists hdf5 2>/dev/null ||
  missing="$missing hdf5"
# SUNDIALS' GMRES has no .pc (Debian): ask the compiler for its header
echo '#include <sunlinsol/sunlinsol_spgmr.h>' | ${CC:-cc} -E - >/dev/null 2>&1 ||
  missing="$missing sundials"
tools=""
command -v mandoc >/dev/null 2>&1 || tools="$tools mandoc"
command -v h5ls >/dev/null 2>&1 || tools="$tools hdf5-tools"
command -v prove >/dev/null 2>&1 || tools="$tools perl"
[ -z "$missing$tools" ] && exit 0

if command -v apt-get >/dev/null 2>&1; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  pkgs="pkg-config libfftw3-dev libgsl-dev libhdf5-dev libsundials-dev$tools"
  echo "shcap: installing$missing$tools through apt-get: $pkgs" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $pkgs >/dev/null
  exit 0
fi
cat >&2 <<MSG
shcap: missing:$missing$tools
Install the development packages for FFTW 3, GSL (>= 2.0), serial HDF5 (>= 1.10, with
the high-level library) and SUNDIALS (>= 6: its GMRES, sunlinsol_spgmr), plus pkg-config,
mandoc and the HDF5 command-line tools, e.g.
  Fedora:  dnf install fftw-devel gsl-devel hdf5-devel sundials-devel pkgconf mandoc hdf5
  macOS:   brew install fftw gsl hdf5 sundials pkg-config mandoc
then run make again.
MSG
exit 1
