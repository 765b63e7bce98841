// expect: precondition_failed
// Overflow of a rational is a compile error in constant evaluation, never a silent wrap.
#include <hamilton/rational.hpp>
#include <cstdint>
constexpr hamilton::rational r = hamilton::rational(INT64_MAX) + 1;
int main() {}
