// expect: hamilton needs C\+\+20
// std: c++17
// A translation unit built below C++20 stops at one #error that says so.
#include <hamilton.hpp>
int main() {}
