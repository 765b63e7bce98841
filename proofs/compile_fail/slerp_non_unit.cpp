// expect: precondition_failed
// slerp interpolates rotations: its arguments must be unit quaternions.
#include <hamilton/interpolation.hpp>
using hamilton::quaternion;
constexpr auto q = hamilton::slerp(quaternion<double>{2.0, 0.0, 0.0, 0.0}, quaternion<double>{1.0, 0.0, 0.0, 0.0}, 0.5);
int main() {}
