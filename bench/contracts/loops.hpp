// bench/contracts/loops.hpp: the measured loops of hamilton_contract_speed, compiled once in each
// contract mode (loops_ignore.cpp, loops_enforce.cpp) and once with no check at all
// (loops_unchecked.cpp calls the detail::unchecked_* forms the public functions are built on).
// LOOP_SUFFIX names the functions of one translation unit. Each translation unit is its own
// shared library with hidden symbols (bench/CMakeLists.txt): the modes give hamilton's inline
// functions different bodies, which one program may not mix (the linker would keep one).
#pragma once

#include <cstddef>

#include <hamilton.hpp>

namespace bench_contracts {
using q_t = hamilton::quaternion<double>;
using v_t = hamilton::vec3<double>;
using m_t = hamilton::mat3<double>;
struct data {
  const q_t* q;
  const q_t* p;
  v_t* v;
  m_t* m;
  q_t* r;
  std::size_t n;
};
#define BENCH_CONTRACTS_API __attribute__((visibility("default")))
#define BENCH_CONTRACTS_DECLARE(suffix)                        \
  BENCH_CONTRACTS_API void rotate_##suffix(const data& d);     \
  BENCH_CONTRACTS_API void to_matrix_##suffix(const data& d);  \
  BENCH_CONTRACTS_API void normalize_##suffix(const data& d);  \
  BENCH_CONTRACTS_API void inverse_##suffix(const data& d);    \
  BENCH_CONTRACTS_API void divide_##suffix(const data& d);
BENCH_CONTRACTS_DECLARE(ignore)
BENCH_CONTRACTS_DECLARE(enforce)
BENCH_CONTRACTS_DECLARE(unchecked)
}  // namespace bench_contracts
