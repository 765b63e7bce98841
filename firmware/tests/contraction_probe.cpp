// firmware/tests/contraction_probe.cpp: compiled with -ffp-contract=fast last, so that the
// fused-multiply-add check has something to find (a check of the check).
#include <hamilton/quaternion.hpp>

hamilton::quaternion<float> contraction_probe(const hamilton::quaternion<float>& p, const hamilton::quaternion<float>& q) {
  return p * q;
}
