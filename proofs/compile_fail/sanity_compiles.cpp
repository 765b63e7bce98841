// expect: compiles
// Sanity check of the harness: the same calls as the failing checks, with valid arguments.
#include <hamilton.hpp>
using namespace hamilton;
constexpr auto q = inverse(quaternion<rational>{1, 2, 3, 4});
constexpr auto r = rational(9, 3) + 1;
static_assert(q * quaternion<rational>{1, 2, 3, 4} == 1 && r == 4);
int main() {}
