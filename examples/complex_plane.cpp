// complex_plane: the article's first two demos. Multiplying by i turns the complex plane a
// quarter turn about 0, so four multiplications bring 1 back: 1 → i → −1 → −i → 1, exactly, in
// integers. Multiplying by w = cos 30° + i sin 30° turns it a twelfth of a turn, so twelve bring 1
// back: in double, to within a rounding error that is measured here and checked against its bound.
// Also Euler's e^{iπ} + 1. Prints the points and draws both series as an SVG.
//   complex_plane [output.svg]      (default: complex_plane.svg in the current directory)

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <hamilton.hpp>
#include <hamilton/functions.hpp>

#include "print.hpp"
#include "svg_plane.hpp"

using hamilton::complex;
using namespace hamilton::complex_literals;

namespace {

constexpr complex<long long> i = 1_i;
constexpr double pi = std::numbers::pi;
constexpr double epsilon = std::numeric_limits<double>::epsilon();  // 2⁻⁵², the ulp of 1
constexpr double u = epsilon / 2;                                    // the unit roundoff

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

// The exact values of cos 30k° and sin 30k°: 0, ±1/2, ±√3/2 or ±1. Each is held as hi + lo,
// hi the nearest double and lo the rest, so that a distance from it is not blurred by the
// rounding of √3/2 (lo is found from one fused multiply-add: (hi + lo)² = 3/4).
struct exact_value {
  double hi, lo;
  const char* text;
};
exact_value cos_30(int k) {
  static const double r = hamilton::math::sqrt(3.0) / 2, r_lo = std::fma(-r, r, 0.75) / (2 * r);
  static const std::array<exact_value, 12> table{{{1, 0, "1"},          {r, r_lo, "sqrt3/2"},   {0.5, 0, "1/2"},
                                                  {0, 0, "0"},          {-0.5, 0, "-1/2"},      {-r, -r_lo, "-sqrt3/2"},
                                                  {-1, 0, "-1"},        {-r, -r_lo, "-sqrt3/2"}, {-0.5, 0, "-1/2"},
                                                  {0, 0, "0"},          {0.5, 0, "1/2"},        {r, r_lo, "sqrt3/2"}}};
  return table[std::size_t(k % 12)];
}
exact_value sin_30(int k) { return cos_30(k + 9); }  // sin θ = cos(θ − 90°)

/** |z − (c + i s)| for exact c and s. */
double distance(const complex<double>& z, const exact_value& c, const exact_value& s) {
  return std::hypot((z.re - c.hi) - c.lo, (z.im - s.hi) - s.lo);
}

/** "w", "w²", ..., "w¹²". */
std::string power_label(int k) {
  static const char* digits[] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                 "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  if (k == 1) return "w";
  return k < 10 ? std::string("w") + digits[k] : std::string("w") + digits[k / 10] + digits[k % 10];
}

int failed_checks = 0;

void check(bool ok, const std::string& what) {
  std::printf("  check: %-70s %s\n", what.c_str(), ok ? "yes" : "NO");
  if (!ok) ++failed_checks;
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
  check(quarter_turns.back() == 1, "back at 1 after four quarter turns, exactly (integers)");

  // The second demo: w = cos 30° + i sin 30°, twelve times.
  const complex<double> w = hamilton::polar(1.0, pi / 6);
  const double w_error = distance(w, cos_30(1), sin_30(1));
  const double step_bound = w_error + std::sqrt(5.0) * u;
  std::printf("\n1 multiplied by w = cos 30 deg + i sin 30 deg = hamilton::polar(1.0, pi/6), twelve times\n");
  std::printf("  w = %s, %.2g ulp from the exact sqrt3/2 + i/2\n", example::to_string(w).c_str(), w_error / epsilon);
  std::printf("  Each product z w rounds by at most sqrt5 u |z w| (u = 2^-53, no FMA), and w carries its own\n"
              "  error, so after k steps |w^k - exact| <= k (|w - exact w| + sqrt5 u) = k x %.2f ulp,\n"
              "  to first order (ulp here is 2^-52, the ulp of 1).\n\n", step_bound / epsilon);
  std::printf("   k   w^k by repeated multiplication: re, im            exact: cos 30k, sin 30k  distance   bound\n");
  std::vector<complex<double>> twelfths{complex<double>::one()};
  bool within = true;
  for (int k = 0; k <= 12; ++k) {
    if (k > 0) twelfths.push_back(twelfths.back() * w);
    const complex<double>& z = twelfths.back();
    const exact_value c = cos_30(k), s = sin_30(k);
    const double d = distance(z, c, s), bound = k * step_bound;
    within = within && d <= bound;
    char exact[40];
    std::snprintf(exact, sizeof exact, "(%s, %s)", c.text, s.text);
    std::printf("  %2d   %-24s %-24s %-24s %5.2f ulp  %5.2f ulp\n", k, example::to_string(z.re).c_str(),
                example::to_string(z.im).c_str(), exact, d / epsilon, bound / epsilon);
  }
  const double back_error = std::hypot(twelfths.back().re - 1, twelfths.back().im);
  char what[160];
  std::snprintf(what, sizeof what, "each w^k within its bound; w^12 is %.2g ulp from 1 (bound %.2f)",
                back_error / epsilon, 12 * step_bound / epsilon);
  check(within && back_error <= 12 * step_bound, what);
  const complex<double> squared = hamilton::pow(w, 12u);  // w², w⁴, w⁸, w⁴ w⁸: four rounded products
  const double squared_error = std::hypot(squared.re - 1, squared.im);
  std::snprintf(what, sizeof what, "pow(w, 12u), by repeated squaring: %.2g ulp from 1 (bound %.2f)",
                squared_error / epsilon, 12 * step_bound / epsilon);
  check(squared_error <= 12 * step_bound, what);

  // Euler: e^{iπ} + 1. In double, π is rounded down by δ = π − pi = 1.2246e-16, so e^{i pi} is
  // −1 + i sin δ = −1 + iδ: what is left is the rounding of π, which sin keeps within an ulp.
  const complex<double> euler = hamilton::exp(complex<double>{0, pi}) + 1.0;
  constexpr double delta = 0x1.1a62633145c07p-53;  // π − pi, rounded (fdlibm's pi_lo)
  std::printf("\nEuler: e^(i pi) + 1 with hamilton::exp(complex<double>{0, pi})\n");
  std::printf("  e^(i pi) + 1 = %s, at a distance %s from 0 (%.2f ulp of 1)\n", example::to_string(euler).c_str(),
              example::to_string(hamilton::abs(euler)).c_str(), hamilton::abs(euler) / epsilon);
  std::printf("  pi in double is short of the real pi by %s, and sin(pi - that) = that\n", example::to_string(delta).c_str());
  std::snprintf(what, sizeof what, "e^(i pi) + 1 = (pi - pi_double) i: re = 0 exactly, im within 1 ulp");
  check(euler.re == 0 && std::fabs(euler.im - delta) <= delta * epsilon, what);

  example::plane_plot plot("Multiplying turns the plane about 0");
  plot.subtitle("\u00d7 i: a quarter turn;  \u00d7 w = cos 30\u00b0 + i sin 30\u00b0: a twelfth of a turn");
  plot.add(series_of(quarter_turns, "1, i, \u22121, \u2212i, 1: times i each step (complex<long long>, exact)", "#1f5fbf",
                     "\u00d7 i"));
  example::plane_series powers_of_w{
      "1, w, w\u00b2, \u2026, w\u00b9\u00b2: times w = polar(1.0, \u03c0/6) each step (complex<double>)", "#d2561c", {}, {}};
  for (int k = 0; k <= 12; ++k)
    powers_of_w.points.push_back({twelfths[std::size_t(k)].re, twelfths[std::size_t(k)].im, k == 0 ? "" : power_label(k)});
  powers_of_w.style = example::step_style::chord;
  powers_of_w.label_distance = -15;
  powers_of_w.label_turn = 0;
  powers_of_w.label_size = 14;
  powers_of_w.dot_radius = 3.5;
  plot.add(powers_of_w);
  if (!plot.write(path)) {
    std::fprintf(stderr, "complex_plane: cannot write %s\n", path.c_str());
    return 1;
  }
  std::printf("wrote %s\n", path.c_str());
  if (failed_checks != 0) {
    std::printf("\n%d check(s) FAILED\n", failed_checks);
    return 1;
  }
  std::printf("\nall checks hold\n");
  return 0;
}
