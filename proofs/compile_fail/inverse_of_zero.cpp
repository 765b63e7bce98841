// expect: precondition_failed
// The inverse of zero, in a constant expression, is a compile error: the precondition fails.
#include <hamilton/quaternion.hpp>
#include <hamilton/rational.hpp>
constexpr auto q = hamilton::inverse(hamilton::quaternion<hamilton::rational>{});
int main() {}
