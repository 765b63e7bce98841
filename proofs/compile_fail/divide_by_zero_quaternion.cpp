// expect: precondition_failed
// p / 0 in a constant expression is a compile error.
#include <hamilton/quaternion.hpp>
constexpr auto q = hamilton::quaternion<double>{1.0, 2.0, 3.0, 4.0} / hamilton::quaternion<double>{0.0, 0.0, 0.0, 0.0};
int main() {}
