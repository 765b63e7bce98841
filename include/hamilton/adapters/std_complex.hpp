// hamilton/adapters/std_complex.hpp: conversions between hamilton::complex and std::complex.
// Layer 9: the one place hamilton includes <complex>.
#pragma once

#include <complex>

#include "../complex.hpp"

namespace hamilton {

/** `std::complex<T>{re, im}` from `complex<T>`. */
template<class T> constexpr std::complex<T> to_std_complex(const complex<T>& c) { return {c.re, c.im}; }
/** `complex<T>{re, im}` from `std::complex<T>`. */
template<class T> constexpr complex<T> from_std_complex(const std::complex<T>& c) { return {c.real(), c.imag()}; }

}  // namespace hamilton
