// expect: precondition_failed.*from_axis_angle: the axis is zero, infinite or NaN
// An infinite axis component fails constant evaluation at from_axis_angle's precondition (the
// axis is finite and not zero), not deep inside the norm or a division.
#include <hamilton/axis_angle.hpp>
#include <limits>
constexpr double inf = std::numeric_limits<double>::infinity();
constexpr auto q = hamilton::from_axis_angle(hamilton::vec3<double>{inf, 1.0, 0.0}, 1.0);
int main() {}
