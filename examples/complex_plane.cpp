// complex_plane: the article's first demo. Multiplying by i turns the complex plane a quarter
// turn about 0, so four multiplications bring 1 back: 1 → i → −1 → −i → 1.
// Prints the points and draws them as an SVG.
//   complex_plane [output.svg]      (default: complex_plane.svg in the current directory)

#include <cstdio>
#include <string>
#include <vector>

#include <hamilton.hpp>

#include "print.hpp"
#include "svg_plane.hpp"

using hamilton::complex;
using namespace hamilton::complex_literals;

namespace {

constexpr complex<long long> i = 1_i;

/** z, z·m, z·m², ..., z·mⁿ. */
template<class T> std::vector<complex<T>> powers(complex<T> z, const complex<T>& m, int n) {
  std::vector<complex<T>> out{z};
  for (int k = 0; k < n; ++k) out.push_back(z *= m);
  return out;
}

/** A label with a typographic minus sign: "−i" for "-i". */
std::string typeset(const std::string& text) {
  std::string s;
  for (char c : text) s += c == '-' ? std::string("\u2212") : std::string(1, c);
  return s;
}

/** The SVG series of points, labelled with their values. */
template<class T>
example::plane_series series_of(const std::vector<complex<T>>& points, std::string name, std::string color,
                                const std::string& step) {
  example::plane_series s{std::move(name), std::move(color), {}, {}};
  for (const complex<T>& z : points)
    s.points.push_back({double(z.re), double(z.im), typeset(example::to_string(z))});
  s.steps.assign(points.size() - 1, step);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "complex_plane.svg";

  static_assert(i * i == -1 && i * i * i * i == 1, "i² = −1, so i⁴ = 1");
  const std::vector<complex<long long>> quarter_turns = powers(complex<long long>::one(), i, 4);

  std::printf("1 multiplied by i, four times: each multiplication is a quarter turn about 0\n");
  for (std::size_t k = 0; k < quarter_turns.size(); ++k) {
    const complex<long long>& z = quarter_turns[k];
    std::printf("  i^%zu = %-3s  at (%2lld, %2lld)\n", k, example::to_string(z).c_str(), z.re, z.im);
  }
  const bool back = quarter_turns.back() == 1;
  std::printf("  back at 1 after four quarter turns: %s\n", back ? "yes" : "NO");

  example::plane_plot plot("Multiplying by i is a quarter turn");
  plot.add(series_of(quarter_turns, "1, i, \u22121, \u2212i, 1: times i each step", "#1f5fbf", "\u00d7 i"));
  if (!plot.write(path)) {
    std::fprintf(stderr, "complex_plane: cannot write %s\n", path.c_str());
    return 1;
  }
  std::printf("wrote %s\n", path.c_str());
  return back ? 0 : 1;
}
