// expect: precondition_failed
// normalize of the zero quaternion is no constant: it has no direction.
#include <hamilton/quaternion.hpp>
constexpr auto q = hamilton::normalize(hamilton::quaternion<double>{0.0, 0.0, 0.0, 0.0});
int main() {}
