// expect: precondition_failed.*from_axis_angle: the axis is zero, infinite or NaN
// A NaN axis component fails constant evaluation at from_axis_angle's precondition, not at the
// first arithmetic on the NaN (which Clang refuses in constant evaluation).
#include <hamilton/axis_angle.hpp>
#include <limits>
constexpr float nan = std::numeric_limits<float>::quiet_NaN();
constexpr auto q = hamilton::from_axis_angle(hamilton::vec3<float>{0.0f, nan, 1.0f}, 1.0f);
int main() {}
