// expect: invalid_euler_sequence_string
// Mixed case ("xYz") is neither extrinsic nor intrinsic: a compile error, also where the sequence is
// a function argument.
#include <hamilton/euler.hpp>
int main() { return int(hamilton::from_euler("xYz", hamilton::vec3<double>{1, 2, 3}).w); }
