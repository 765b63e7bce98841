// expect: precondition_failed
// Constant evaluation fails on a violated precondition in every mode, also in OBSERVE, where the
// run time checks nothing.
#define HAMILTON_CONTRACT_MODE HAMILTON_CONTRACT_OBSERVE
#include <hamilton/rotation.hpp>
using namespace hamilton;
constexpr auto v = rotate(quaternion<double>{2.0, 0.0, 0.0, 0.0}, vec3<double>{1.0, 0.0, 0.0});
int main() {}
