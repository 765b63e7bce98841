// Proofs for adapters/std_complex.hpp: conversions to and from std::complex. static_assert only.
#include <hamilton/adapters/std_complex.hpp>

namespace {
using namespace hamilton;
static_assert(from_std_complex(std::complex<double>(1.5, -2.0)) == complex<double>{1.5, -2.0}, "from std::complex");
static_assert(to_std_complex(complex<float>{3.0f, 4.0f}) == std::complex<float>(3.0f, 4.0f), "to std::complex");
static_assert(from_std_complex(to_std_complex(complex<double>{0.25, 8.0})) == complex<double>{0.25, 8.0}, "a round trip is the identity");
}  // namespace
