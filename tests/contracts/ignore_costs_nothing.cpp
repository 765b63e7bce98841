// tests/contracts/ignore_costs_nothing.cpp: in IGNORE mode a precondition costs nothing. Each
// checked_* function calls a public function that checks a precondition; its plain_* twin calls
// the unchecked form the public function is built on, with no check at all. same_code.cmake compiles this file at -O2 and
// passes when each pair compiles to the same instructions (also the loops: the check must not
// keep the vectorizer out).
#define HAMILTON_CONTRACT_MODE HAMILTON_CONTRACT_IGNORE
#include <hamilton.hpp>

using hamilton::mat3;
using hamilton::quaternion;
using hamilton::vec3;

extern "C" {
vec3<double> checked_rotate(const quaternion<double>& q, const vec3<double>& v) { return hamilton::rotate(q, v); }
vec3<double> plain_rotate(const quaternion<double>& q, const vec3<double>& v) { return hamilton::detail::unchecked_rotate(q, v); }
void checked_rotate_all(const quaternion<float>* q, vec3<float>* v, int n) {
  for (int i = 0; i < n; ++i) v[i] = hamilton::rotate(q[i], v[i]);
}
void plain_rotate_all(const quaternion<float>* q, vec3<float>* v, int n) {
  for (int i = 0; i < n; ++i) v[i] = hamilton::detail::unchecked_rotate(q[i], v[i]);
}
mat3<double> checked_to_matrix(const quaternion<double>& q) { return hamilton::to_matrix(q); }
mat3<double> plain_to_matrix(const quaternion<double>& q) { return hamilton::detail::unchecked_to_matrix(q); }
quaternion<double> checked_normalize(const quaternion<double>& q) { return hamilton::normalize(q); }
quaternion<double> plain_normalize(const quaternion<double>& q) { return hamilton::detail::unchecked_normalize(q); }
quaternion<double> checked_inverse(const quaternion<double>& q) { return hamilton::inverse(q); }
quaternion<double> plain_inverse(const quaternion<double>& q) { return hamilton::detail::unchecked_inverse(q); }
quaternion<double> checked_divide(const quaternion<double>& p, const quaternion<double>& q) { return p / q; }
quaternion<double> plain_divide(const quaternion<double>& p, const quaternion<double>& q) {
  return hamilton::detail::unchecked_divide(p, q);
}
}
