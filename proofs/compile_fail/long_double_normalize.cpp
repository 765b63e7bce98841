// expect: enable_real_field_scalar
// long double has no hamilton::math functions, so it is no real_field_scalar: normalize does
// not compile, and the error names the concept's opt-in.
#include <hamilton/quaternion.hpp>
auto q = hamilton::normalize(hamilton::quaternion<long double>{1, 2, 3, 4});
int main() {}
