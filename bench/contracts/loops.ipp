// bench/contracts/loops.ipp: the loops, for one suffix; ROTATE etc. name the functions measured.
namespace bench_contracts {
#define BENCH_CONTRACTS_CAT2(a, b) a##_##b
#define BENCH_CONTRACTS_CAT(a, b) BENCH_CONTRACTS_CAT2(a, b)
void BENCH_CONTRACTS_CAT(rotate, LOOP_SUFFIX)(const data& d) {
  for (std::size_t i = 0; i < d.n; ++i) d.v[i] = ROTATE(d.q[i], d.v[i]);
}
void BENCH_CONTRACTS_CAT(to_matrix, LOOP_SUFFIX)(const data& d) {
  for (std::size_t i = 0; i < d.n; ++i) d.m[i] = TO_MATRIX(d.q[i]);
}
void BENCH_CONTRACTS_CAT(normalize, LOOP_SUFFIX)(const data& d) {
  for (std::size_t i = 0; i < d.n; ++i) d.r[i] = NORMALIZE(d.p[i]);
}
void BENCH_CONTRACTS_CAT(inverse, LOOP_SUFFIX)(const data& d) {
  for (std::size_t i = 0; i < d.n; ++i) d.r[i] = INVERSE(d.p[i]);
}
void BENCH_CONTRACTS_CAT(divide, LOOP_SUFFIX)(const data& d) {
  for (std::size_t i = 0; i < d.n; ++i) d.r[i] = DIVIDE(d.p[i], d.q[i]);
}
}  // namespace bench_contracts
