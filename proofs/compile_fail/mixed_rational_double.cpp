// expect: no match for|invalid operands
// A rational quaternion times a double would round the double silently: it does not compile
// (the same for int with unsigned, and for compound assignments that would narrow).
#include <hamilton/quaternion.hpp>
#include <hamilton/rational.hpp>
auto q = hamilton::quaternion<hamilton::rational>{1, 2, 3, 4} * 0.5;
int main() {}
