# shcap build configuration; override on the command line (make PREFIX=$HOME/.local).
VERSION = 0.1.0

PREFIX    = /usr/local
BINDIR    = $(PREFIX)/bin
LIBDIR    = $(PREFIX)/lib
INCDIR    = $(PREFIX)/include
MANDIR    = $(PREFIX)/share/man
DATADIR   = $(PREFIX)/share/shcap

CC        = cc
AR        = ar
PKGS      = fftw3 gsl hdf5
OPENMP    = -fopenmp

# Recursive (=) so that pkg-config is asked when a recipe runs, after `make deps`.
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
# The HDF5 high-level library (file images, H5LT) sits beside libhdf5 but has no .pc
# of its own on Debian.
HDF5_HL    = -lhdf5_hl

# -fno-math-errno: nothing reads errno after <math.h> calls, and it lets GCC vectorise
# the sqrt of the Green's-function kernels.
CFLAGS    = -O2 -g -std=c11 -Wall -Wextra -fno-math-errno $(OPENMP)
CPPFLAGS  = -D_XOPEN_SOURCE=700 -DSHCAP_VERSION=\"$(VERSION)\" -Ilib $(PKG_CFLAGS)
LDFLAGS   = $(OPENMP)
LDLIBS    = $(HDF5_HL) $(PKG_LIBS) -lm
