// expect: precondition_failed
// The inverse of the complex zero is no constant.
#include <hamilton/complex.hpp>
constexpr auto z = hamilton::inverse(hamilton::complex<double>{0.0, 0.0});
int main() {}
