/* A tiny TAP producer for shcap unit tests: each check prints "ok N - what" or
 * "not ok N - what" with the numbers, and done_testing() prints the plan and sets the
 * exit status. Header-only, one test program per file. */
#ifndef SHCAP_TAP_H
#define SHCAP_TAP_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#define TAP_UNUSED __attribute__((unused))

static int tap_count, tap_failed;

static int tap_report(int pass, const char *fmt, va_list ap)
{
	tap_count++;
	if (!pass)
		tap_failed++;
	printf("%sok %d - ", pass ? "" : "not ", tap_count);
	vprintf(fmt, ap);
	putchar('\n');
	return pass;
}

/* Pass when cond is true. */
TAP_UNUSED static int ok(int cond, const char *fmt, ...)
{
	va_list ap;
	int r;

	va_start(ap, fmt);
	r = tap_report(cond, fmt, ap);
	va_end(ap);
	return r;
}

/* Pass when |got - want| <= atol (and got is finite). */
TAP_UNUSED static int ok_abs(double got, double want, double atol, const char *fmt, ...)
{
	va_list ap;
	int r, pass = isfinite(got) && fabs(got - want) <= atol;

	va_start(ap, fmt);
	r = tap_report(pass, fmt, ap);
	va_end(ap);
	printf("#   got %.17g want %.17g |diff| %.3g atol %.3g\n", got, want,
	       fabs(got - want), atol);
	return r;
}

/* Pass when |got - want| <= rtol |want| (and got is finite). */
TAP_UNUSED static int ok_rel(double got, double want, double rtol, const char *fmt, ...)
{
	va_list ap;
	double rel = fabs(got - want) / (want != 0 ? fabs(want) : 1.0);
	int r, pass = isfinite(got) && rel <= rtol;

	va_start(ap, fmt);
	r = tap_report(pass, fmt, ap);
	va_end(ap);
	printf("#   got %.17g want %.17g rel %.3g rtol %.3g\n", got, want, rel, rtol);
	return r;
}

TAP_UNUSED static int done_testing(void)
{
	printf("1..%d\n", tap_count);
	return tap_failed ? 1 : 0;
}

#endif
