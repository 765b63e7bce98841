// expect: precondition_failed
// pow(q, n) with n < 0 needs an inverse; integers have none, so it is a violated precondition.
#include <hamilton/functions.hpp>
constexpr auto q = hamilton::pow(hamilton::quaternion<int>{1, 1, 0, 0}, -1);
int main() {}
