// expect: field_scalar
// inverse needs a field; the error names the concept that int does not satisfy.
#include <hamilton/quaternion.hpp>
auto q = hamilton::inverse(hamilton::quaternion<int>{1, 0, 0, 0});
int main() {}
