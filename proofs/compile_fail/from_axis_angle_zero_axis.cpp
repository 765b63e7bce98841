// expect: precondition_failed.*from_axis_angle: the axis is zero, infinite or NaN
// A rotation needs an axis: from_axis_angle with the zero vector fails constant evaluation.
#include <hamilton/axis_angle.hpp>
constexpr auto q = hamilton::from_axis_angle(hamilton::vec3<double>{0.0, 0.0, 0.0}, 1.0);
int main() {}
