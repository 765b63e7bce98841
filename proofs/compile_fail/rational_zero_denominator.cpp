// expect: precondition_failed
// n / 0 is no rational.
#include <hamilton/rational.hpp>
constexpr hamilton::rational r(1, 0);
int main() {}
