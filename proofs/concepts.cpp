// Proofs for concepts.hpp: what each scalar concept accepts and rejects. static_assert only.
#include <hamilton/concepts.hpp>

#include <string>

namespace proofs {
struct no_product {  // adds and subtracts, but has no *
  int v;
  constexpr no_product(int n = 0) : v(n) {}
  friend constexpr no_product operator+(no_product a, no_product b) { return a.v + b.v; }
  friend constexpr no_product operator-(no_product a, no_product b) { return a.v - b.v; }
  friend constexpr no_product operator-(no_product a) { return -a.v; }
  friend constexpr bool operator==(no_product, no_product) = default;
};
}  // namespace proofs

namespace {
using hamilton::field_scalar, hamilton::real_field_scalar, hamilton::ring_scalar;
using proofs::no_product;

static_assert(ring_scalar<int> && ring_scalar<long long> && ring_scalar<float> && ring_scalar<double>, "the arithmetic types are rings");
static_assert(!ring_scalar<bool>, "bool is not a ring scalar (true + true is 2)");
static_assert(!ring_scalar<int*> && !ring_scalar<const double*>, "a pointer is not a ring scalar");
static_assert(!ring_scalar<std::string>, "std::string is not a ring scalar (+ concatenates, no *)");
static_assert(!ring_scalar<no_product>, "a type without * is not a ring scalar");
static_assert(!field_scalar<int> && !field_scalar<long long> && !field_scalar<unsigned>, "integers are not fields: 7 / 2 truncates");
static_assert(field_scalar<float> && field_scalar<double>, "floating point is a field");
static_assert(real_field_scalar<float> && real_field_scalar<double> && !real_field_scalar<int>, "the real fields");
}  // namespace
