// The sanity check of the strict-warnings test: each function below warns under one of its
// flags, so this file must fail, with a diagnostic for each flag (as GCC or Clang names it), or
// else the flag list or -Werror has been lost and the test would pass anything.
// expect: Werror
// expect: unused-variable
// expect: unused-parameter
// expect: pedantic|gnu-statement-expression
// expect: [=W]shadow
// expect: [=W]conversion|implicit-int-conversion
// expect: sign-conversion
// expect: double-promotion
// expect: old-style-cast
// expect: cast-qual
// expect: [=W]undef
#include "hamilton/config.hpp"

namespace sanity {
void wall() { int unused = 0; }                           // -Wall
int wextra(int unused) { return 0; }                      // -Wextra
int wpedantic() { return ({ 1; }); }                      // -Wpedantic: a GNU extension
int wshadow(int x) { { int x = 2; return x; } }           // -Wshadow
short wconversion(int i) { return i; }                    // -Wconversion
unsigned wsign_conversion(int i) { return i; }            // -Wsign-conversion
double wdouble_promotion(float f) { return f * 2.0; }     // -Wdouble-promotion
int wold_style_cast(double d) { return (int)d; }          // -Wold-style-cast
char* wcast_qual(const char* p) { return (char*)p; }      // -Wcast-qual (and old-style)
#if HAMILTON_NOT_A_MACRO                                  // -Wundef
#endif
}  // namespace sanity
