// expect: precondition_failed
// In floating point too: inverse of a zero quaternion<double> is no constant.
#include <hamilton/quaternion.hpp>
constexpr auto q = hamilton::inverse(hamilton::quaternion<double>{0.0, 0.0, 0.0, 0.0});
int main() {}
