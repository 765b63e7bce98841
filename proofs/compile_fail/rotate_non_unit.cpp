// expect: precondition_failed
// rotate assumes a unit quaternion; over the rationals that is checked exactly.
#include <hamilton/rational.hpp>
#include <hamilton/rotation.hpp>
using namespace hamilton;
constexpr auto v = rotate(quaternion<rational>{2, 0, 0, 0}, vec3<rational>{1, 0, 0});
int main() {}
