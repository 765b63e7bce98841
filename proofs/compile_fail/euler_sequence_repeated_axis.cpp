// expect: invalid_euler_sequence_string
// An Euler sequence with two equal consecutive axes ("xxz") does not compile: euler_sequence's constructor
// from a string literal is consteval.
#include <hamilton/euler.hpp>
constexpr hamilton::euler_sequence s = "xxz";
int main() { return s.axis(0); }
