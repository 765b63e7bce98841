// expect: no match for|no viable overloaded
// q *= 0.5 would have to store a double product in an int quaternion: it does not compile.
#include <hamilton/quaternion.hpp>
int main() {
  hamilton::quaternion<int> q{1, 2, 3, 4};
  q *= 0.5;
}
