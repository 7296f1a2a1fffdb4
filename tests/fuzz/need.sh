#!/bin/sh
# Install what a hostile-input target needs when it is missing (make fuzz, check-valgrind):
#   need.sh COMMAND PACKAGE        COMMAND is not found: install Debian's PACKAGE
#   need.sh --fuzzer CC PACKAGE    CC cannot link -fsanitize=fuzzer: install PACKAGE
# Through apt-get as root or with sudo; elsewhere say what to install and fail.
set -eu
if [ "$1" = --fuzzer ]; then
	cc=$2 pkg=$3
	t=$(mktemp -d "${TMPDIR:-/tmp}/shcap-need.XXXXXX")
	trap 'rm -rf "$t"' EXIT
	printf '%s\n' '#include <stddef.h>' '#include <stdint.h>' \
		'int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }' \
		> "$t/f.c"
	"$cc" -fsanitize=fuzzer,address -o "$t/f" "$t/f.c" >/dev/null 2>&1 && exit 0
	what="$cc's libFuzzer runtime"
else
	command -v "$1" >/dev/null 2>&1 && exit 0
	pkg=$2 what=$1
fi
if command -v apt-get >/dev/null 2>&1; then
	sudo=""
	[ "$(id -u)" -eq 0 ] || sudo="sudo"
	echo "shcap: installing $pkg through apt-get for $what" >&2
	$sudo apt-get update -qq
	DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "$pkg" >/dev/null
	exit 0
fi
echo "shcap: $what is missing: install $pkg (or your system's equivalent)" >&2
exit 1
